#include "optim/precondition/hdf5_columns.h"

#include <algorithm>
#include <map>

namespace shelfplan::h5 {

H5::Group create_group(H5::Group& parent, const std::string& name) {
  // Object modification times would make two runs of the same data differ in bytes.
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw H5::GroupIException("create_group", "cannot create group " + name);
  // The C++ wrapper takes its own reference; drop ours, or the group (and with it the file)
  // would stay open until the process ends.
  H5::Group group(id);
  if (H5Iget_ref(id) > 1) H5Idec_ref(id);
  return group;
}

H5::DataSet create_column(H5::Group& group, const std::string& name, const H5::DataType& file_type,
                          size_t rows, size_t cols, const ColumnOptions& options) {
  const int rank = cols ? 2 : 1;
  hsize_t dims[2] = {rows, cols};
  hsize_t chunk[2] = {std::clamp<hsize_t>(rows, 1, options.chunk_rows), std::max<hsize_t>(cols, 1)};
  H5::DataSpace space(rank, dims);
  H5::DSetCreatPropList dcpl;
  dcpl.setChunk(rank, chunk);
  // HDF5 refuses filters on variable-length data (their chunks hold heap references only).
  if (!file_type.isVariableStr()) {
    dcpl.setFletcher32();
    dcpl.setShuffle();
    if (options.deflate_level > 0) dcpl.setDeflate(options.deflate_level);
  }
  H5Pset_obj_track_times(dcpl.getId(), false);
  return group.createDataSet(name, file_type, space, dcpl);
}

size_t column_rows(const H5::Group& group, const std::string& name, size_t cols) {
  if (!group.nameExists(name)) throw FormatError(name + ": missing");
  const H5::DataSet ds = group.openDataSet(name);
  const H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  const int want = cols ? 2 : 1;
  if (rank != want)
    throw FormatError(name + ": rank " + std::to_string(rank) + ", expected " +
                      std::to_string(want));
  hsize_t dims[2] = {0, 0};
  space.getSimpleExtentDims(dims);
  if (cols && dims[1] != cols)
    throw FormatError(name + ": " + std::to_string(dims[1]) + " columns, expected " +
                      std::to_string(cols));
  return dims[0];
}

void write_names_attribute(H5::H5Object& object, const std::vector<std::string>& names) {
  size_t len = 1;
  for (const auto& n : names) len = std::max(len, n.size());
  std::vector<char> buf(std::max<size_t>(names.size(), 1) * len, '\0');
  for (size_t i = 0; i < names.size(); ++i)
    std::copy(names[i].begin(), names[i].end(), &buf[i * len]);
  H5::StrType type(H5::PredType::C_S1, len);
  type.setStrpad(H5T_STR_NULLPAD);
  hsize_t dims[1] = {names.size()};
  H5::DataSpace space = names.empty() ? H5::DataSpace(H5S_NULL) : H5::DataSpace(1, dims);
  H5::Attribute a = object.createAttribute("names", type, space);
  if (!names.empty()) a.write(type, buf.data());
}

std::vector<std::string> read_names_attribute(const H5::H5Object& object) {
  if (!object.attrExists("names")) throw FormatError("attribute 'names' missing");
  const H5::Attribute a = object.openAttribute("names");
  const H5::DataSpace space = a.getSpace();
  if (space.getSimpleExtentType() == H5S_NULL) return {};
  const H5::StrType type = a.getStrType();
  if (type.isVariableStr()) throw FormatError("attribute 'names': variable-length strings");
  const size_t len = type.getSize();
  const hssize_t n = space.getSimpleExtentNpoints();
  std::vector<char> buf(static_cast<size_t>(n) * len);
  a.read(type, buf.data());
  std::vector<std::string> names;
  for (hssize_t i = 0; i < n; ++i) {
    const char* s = &buf[static_cast<size_t>(i) * len];
    names.emplace_back(s, std::find(s, s + len, '\0'));
  }
  return names;
}

void write_coded(H5::Group& group, const std::string& name, const std::vector<std::string>& values,
                 const ColumnOptions& options) {
  std::map<std::string, uint16_t> code;
  std::vector<std::string> names;
  std::vector<uint16_t> codes;
  codes.reserve(values.size());
  for (const auto& v : values) {
    auto [it, fresh] = code.emplace(v, static_cast<uint16_t>(names.size()));
    if (fresh) {
      if (names.size() == 65535) throw FormatError(name + ": more than 65535 distinct values");
      names.push_back(v);
    }
    codes.push_back(it->second);
  }
  H5::DataSet ds = create_column(group, name, Types<uint16_t>::file(), codes.size(), 0, options);
  if (!codes.empty()) ds.write(codes.data(), Types<uint16_t>::mem());
  write_names_attribute(ds, names);
}

std::vector<std::string> read_coded(const H5::Group& group, const std::string& name,
                                    size_t expected_rows) {
  const std::vector<uint16_t> codes = read_column<uint16_t>(group, name, 0, expected_rows);
  std::vector<std::string> names;
  try {
    names = read_names_attribute(group.openDataSet(name));
  } catch (const FormatError& e) {
    throw FormatError(name + ": " + e.what());
  }
  std::vector<std::string> out;
  out.reserve(codes.size());
  for (size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] >= names.size())
      throw FormatError(name + "[" + std::to_string(i) + "]: code " + std::to_string(codes[i]) +
                        " outside its " + std::to_string(names.size()) + " names");
    out.push_back(names[codes[i]]);
  }
  return out;
}

void write_strings(H5::Group& group, const std::string& name,
                   const std::vector<std::string>& values, const ColumnOptions& options) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::DataSet ds = create_column(group, name, type, values.size(), 0, options);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  if (!ptrs.empty()) ds.write(ptrs.data(), type);
}

std::vector<std::string> read_strings(const H5::Group& group, const std::string& name,
                                      size_t expected_rows) {
  const size_t rows = column_rows(group, name, 0);
  if (rows != expected_rows)
    throw FormatError(name + ": " + std::to_string(rows) + " rows, expected " +
                      std::to_string(expected_rows));
  const H5::DataSet ds = group.openDataSet(name);
  if (ds.getTypeClass() != H5T_STRING) throw FormatError(name + ": not a string column");
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  std::vector<char*> ptrs(rows, nullptr);
  if (rows) ds.read(ptrs.data(), type);
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (rows) {
    H5::DataSpace space = ds.getSpace();
    H5Dvlen_reclaim(type.getId(), space.getId(), H5P_DEFAULT, ptrs.data());
  }
  return out;
}

void write_attribute(H5::H5Object& object, const std::string& name, uint64_t value) {
  H5::Attribute a = object.createAttribute(name, H5::PredType::STD_U64LE, H5::DataSpace());
  a.write(H5::PredType::NATIVE_UINT64, &value);
}

void write_attribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, std::max<size_t>(value.size(), 1));
  type.setStrpad(H5T_STR_NULLPAD);
  H5::Attribute a = object.createAttribute(name, type, H5::DataSpace());
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  a.write(type, padded.data());
}

uint64_t read_u64_attribute(const H5::H5Object& object, const std::string& name) {
  if (!object.attrExists(name)) throw FormatError("attribute '" + name + "' missing");
  const H5::Attribute a = object.openAttribute(name);
  if (a.getTypeClass() != H5T_INTEGER)
    throw FormatError("attribute '" + name + "': not an integer");
  uint64_t v = 0;
  a.read(H5::PredType::NATIVE_UINT64, &v);
  return v;
}

std::string read_string_attribute(const H5::H5Object& object, const std::string& name) {
  if (!object.attrExists(name)) throw FormatError("attribute '" + name + "' missing");
  const H5::Attribute a = object.openAttribute(name);
  if (a.getTypeClass() != H5T_STRING) throw FormatError("attribute '" + name + "': not a string");
  const H5::StrType type = a.getStrType();
  if (type.isVariableStr()) {
    H5std_string s;
    a.read(type, s);
    return s;
  }
  std::vector<char> buf(type.getSize());
  a.read(type, buf.data());
  return std::string(buf.begin(), std::find(buf.begin(), buf.end(), '\0'));
}

}  // namespace shelfplan::h5
