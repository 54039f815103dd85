#pragma once
// Private to optim/precondition: columns (1-D or rows x cols) in HDF5 groups through the C++
// API, chunked, shuffled, deflated and Fletcher-32 checksummed, with object timestamps off so
// equal data gives equal bytes. String columns are stored as uint16 codes plus a "names"
// attribute (the vocabulary, in order of first appearance), or as variable-length strings.
#include <H5Cpp.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shelfplan::h5 {

// Thrown by the readers with the HDF5 path of the offending object.
struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <typename T>
struct Types;
template <>
struct Types<double> {
  static const H5::PredType& file() { return H5::PredType::IEEE_F64LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_DOUBLE; }
};
template <>
struct Types<float> {
  static const H5::PredType& file() { return H5::PredType::IEEE_F32LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_FLOAT; }
};
template <>
struct Types<uint8_t> {
  static const H5::PredType& file() { return H5::PredType::STD_U8LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT8; }
};
template <>
struct Types<uint16_t> {
  static const H5::PredType& file() { return H5::PredType::STD_U16LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT16; }
};
template <>
struct Types<int32_t> {
  static const H5::PredType& file() { return H5::PredType::STD_I32LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_INT32; }
};
template <>
struct Types<uint32_t> {
  static const H5::PredType& file() { return H5::PredType::STD_U32LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT32; }
};
template <>
struct Types<uint64_t> {
  static const H5::PredType& file() { return H5::PredType::STD_U64LE; }
  static const H5::PredType& mem() { return H5::PredType::NATIVE_UINT64; }
};

struct ColumnOptions {
  int deflate_level = 6;
  size_t chunk_rows = 4096;
};

H5::Group create_group(H5::Group& parent, const std::string& name);

// A dataset of `rows` x `cols` (cols 0: 1-D) of file type `file_type`, chunked and filtered.
H5::DataSet create_column(H5::Group& group, const std::string& name, const H5::DataType& file_type,
                          size_t rows, size_t cols, const ColumnOptions& options);

template <typename T>
void write_column(H5::Group& group, const std::string& name, const std::vector<T>& values,
                  size_t cols, const ColumnOptions& options) {
  const size_t rows = cols ? values.size() / cols : values.size();
  H5::DataSet ds = create_column(group, name, Types<T>::file(), rows, cols, options);
  if (!values.empty()) ds.write(values.data(), Types<T>::mem());
}

// Rows of the column `name`; checks the rank and the column count (cols 0: 1-D).
size_t column_rows(const H5::Group& group, const std::string& name, size_t cols);

template <typename T>
std::vector<T> read_column(const H5::Group& group, const std::string& name, size_t cols,
                           size_t expected_rows) {
  const size_t rows = column_rows(group, name, cols);
  if (rows != expected_rows)
    throw FormatError(name + ": " + std::to_string(rows) + " rows, expected " +
                      std::to_string(expected_rows));
  std::vector<T> v(rows * (cols ? cols : 1));
  if (!v.empty()) group.openDataSet(name).read(v.data(), Types<T>::mem());
  return v;
}

// Strings as codes + a "names" attribute.
void write_coded(H5::Group& group, const std::string& name, const std::vector<std::string>& values,
                 const ColumnOptions& options);
std::vector<std::string> read_coded(const H5::Group& group, const std::string& name,
                                    size_t expected_rows);
// A "names" attribute (fixed-length strings) on an object, e.g. bit names of a bit mask.
void write_names_attribute(H5::H5Object& object, const std::vector<std::string>& names);
std::vector<std::string> read_names_attribute(const H5::H5Object& object);

// Variable-length UTF-8 strings.
void write_strings(H5::Group& group, const std::string& name,
                   const std::vector<std::string>& values, const ColumnOptions& options);
std::vector<std::string> read_strings(const H5::Group& group, const std::string& name,
                                      size_t expected_rows);

// Scalar attributes.
void write_attribute(H5::H5Object& object, const std::string& name, uint64_t value);
void write_attribute(H5::H5Object& object, const std::string& name, const std::string& value);
uint64_t read_u64_attribute(const H5::H5Object& object, const std::string& name);
std::string read_string_attribute(const H5::H5Object& object, const std::string& name);

}  // namespace shelfplan::h5
