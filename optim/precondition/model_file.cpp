#include "optim/precondition/model_file.h"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace shelfplan::precondition {
namespace {

constexpr size_t kFixedHeader = 24;

template <typename T>
void put(std::string* out, T value) {
  for (size_t i = 0; i < sizeof(T); ++i)
    out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

template <typename T>
T get(const std::string& in, size_t at) {
  T v = 0;
  for (size_t i = 0; i < sizeof(T); ++i)
    v |= static_cast<T>(static_cast<unsigned char>(in[at + i])) << (8 * i);
  return v;
}

ModelResult fail(ModelStatus s, const std::string& path, const std::string& what) {
  return {s, path + ": " + what};
}

nlohmann::json sizes_json(const ModelSizes& s) {
  return {{"object_points", s.object_points},
          {"environment_points", s.environment_points},
          {"centers", s.centers},
          {"neighbours", s.neighbours},
          {"point_width", s.point_width},
          {"group_width", s.group_width},
          {"center_width", s.center_width},
          {"global_width", s.global_width},
          {"head_width", s.head_width},
          {"param_to_head", s.param_to_head},
          {"joint_cloud", s.joint_cloud}};
}

ModelSizes sizes_from_json(const nlohmann::json& j) {
  ModelSizes s;
  s.object_points = j.at("object_points").get<int>();
  s.environment_points = j.at("environment_points").get<int>();
  s.centers = j.at("centers").get<int>();
  s.neighbours = j.at("neighbours").get<int>();
  s.point_width = j.at("point_width").get<int>();
  s.group_width = j.at("group_width").get<int>();
  s.center_width = j.at("center_width").get<int>();
  s.global_width = j.at("global_width").get<int>();
  s.head_width = j.at("head_width").get<int>();
  s.param_to_head = j.value("param_to_head", false);  // absent: a file from before the option
  s.joint_cloud = j.value("joint_cloud", false);      // likewise
  return s;
}

std::string header_text(const ModelInfo& info) {
  const nlohmann::json j = {{"variant", to_string(info.variant)},
                            {"sizes", sizes_json(info.sizes)},
                            {"features",
                             {{"position", kPositionFeatures},
                              {"segment", kSegmentFeatures},
                              {"parameter", kParamFeatures},
                              {"position_scale_m", kPositionScale}}},
                            {"param_mean", info.param_mean},
                            {"param_std", info.param_std},
                            {"threshold", info.threshold},
                            {"calibration", {{"a", info.calibration_a}, {"b", info.calibration_b}}},
                            {"trained_on", info.trained_on}};
  return j.dump();
}

// Parses and checks the header; the message says which field is wrong.
ModelResult parse_header(const std::string& path, const std::string& text, ModelInfo* info) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return fail(ModelStatus::kIncompatible, path, std::string("header is not JSON: ") + e.what());
  }
  std::string field = "variant";
  try {
    const auto variant = parse_variant(j.at("variant").get<std::string>());
    if (!variant)
      return fail(ModelStatus::kIncompatible, path,
                  "header field variant: unknown '" + j.at("variant").get<std::string>() + "'");
    info->variant = *variant;
    field = "sizes";
    info->sizes = sizes_from_json(j.at("sizes"));
    std::string bad = info->sizes.validate();
    if (bad.empty()) bad = check_variant_sizes(info->variant, info->sizes);
    if (!bad.empty()) return fail(ModelStatus::kIncompatible, path, "header field sizes: " + bad);
    field = "features";
    const auto& f = j.at("features");
    if (f.at("position").get<int>() != kPositionFeatures ||
        f.at("segment").get<int>() != kSegmentFeatures ||
        f.at("parameter").get<int>() != kParamFeatures ||
        f.at("position_scale_m").get<double>() != kPositionScale)
      return fail(ModelStatus::kIncompatible, path,
                  "header field features: made for other input features than this build's");
    field = "param_mean";
    info->param_mean = j.at("param_mean").get<std::vector<float>>();
    field = "param_std";
    info->param_std = j.at("param_std").get<std::vector<float>>();
    if (info->param_mean.size() != kParamFeatures || info->param_std.size() != kParamFeatures)
      return fail(ModelStatus::kIncompatible, path,
                  "header fields param_mean/param_std: need " + std::to_string(kParamFeatures) +
                      " values each");
    for (float s : info->param_std)
      if (!(s > 0)) return fail(ModelStatus::kIncompatible, path, "header field param_std: <= 0");
    field = "threshold";
    info->threshold = j.at("threshold").get<double>();
    if (!(info->threshold > 0 && info->threshold < 1))
      return fail(ModelStatus::kIncompatible, path, "header field threshold: not in (0, 1)");
    field = "calibration";
    info->calibration_a = j.at("calibration").at("a").get<double>();
    info->calibration_b = j.at("calibration").at("b").get<double>();
    field = "trained_on";
    info->trained_on = j.at("trained_on").get<std::string>();
  } catch (const std::exception& e) {
    return fail(ModelStatus::kIncompatible, path, "header field " + field + ": " + e.what());
  }
  return {};
}

std::string record_bytes(const ModelRecord& record) {
  const std::string header = header_text(record.info);
  std::string bytes(kModelFileMagic, sizeof kModelFileMagic);
  put<uint32_t>(&bytes, kModelFileVersion);
  put<uint32_t>(&bytes, static_cast<uint32_t>(header.size()));
  put<uint64_t>(&bytes, record.weights.size());
  bytes += header;
  bytes += record.weights;
  put<uint64_t>(&bytes, fnv1a64(bytes.data(), bytes.size()));
  return bytes;
}

// The record at `at` of `bytes` (the whole file); `*end` receives where it ends.
ModelResult read_record(const std::string& path, const std::string& bytes, size_t at,
                        ModelRecord* record, size_t* end) {
  const std::string member = at == 0 ? "" : "member at byte " + std::to_string(at) + ": ";
  const size_t left = bytes.size() - at;
  if (left < sizeof kModelFileMagic ||
      std::memcmp(bytes.data() + at, kModelFileMagic, sizeof kModelFileMagic) != 0)
    return at == 0 ? fail(ModelStatus::kBadMagic, path,
                          "not a shelfplan precondition model (bad magic)")
                   : fail(ModelStatus::kBadChecksum, path,
                          std::to_string(left) + " unexpected bytes after the checksum");
  if (left < kFixedHeader + 8)
    return fail(ModelStatus::kTruncated, path,
                member + "truncated: " + std::to_string(left) + " bytes");
  const uint32_t version = get<uint32_t>(bytes, at + 8);
  if (version != kModelFileVersion)
    return fail(ModelStatus::kBadVersion, path,
                member + "format version " + std::to_string(version) + ", this build reads " +
                    std::to_string(kModelFileVersion));
  const uint64_t h = get<uint32_t>(bytes, at + 12), w = get<uint64_t>(bytes, at + 16);
  const uint64_t want = kFixedHeader + h + w + 8;
  if (h > left || w > left || left < want)
    return fail(ModelStatus::kTruncated, path,
                member + "truncated: " + std::to_string(left) + " bytes, the header announces " +
                    std::to_string(want));
  if (get<uint64_t>(bytes, at + want - 8) != fnv1a64(bytes.data() + at, want - 8))
    return fail(ModelStatus::kBadChecksum, path,
                member + "checksum mismatch (the file was altered)");
  ModelResult r = parse_header(path, bytes.substr(at + kFixedHeader, h), &record->info);
  if (!r.ok()) return r;
  record->weights = bytes.substr(at + kFixedHeader + h, w);
  *end = at + want;
  return {};
}

}  // namespace

uint64_t fnv1a64(const char* data, size_t size) {
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

ModelResult write_model_file(const std::string& path, const std::vector<ModelRecord>& records) {
  std::string bytes;
  for (const ModelRecord& r : records) bytes += record_bytes(r);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return fail(ModelStatus::kMissing, path, "cannot write (does the directory exist?)");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out.good()) {
      std::filesystem::remove(tmp);
      return fail(ModelStatus::kMissing, path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    return fail(ModelStatus::kMissing, path, "cannot write: " + ec.message());
  }
  return {};
}

ModelResult read_model_file(const std::string& path, std::vector<ModelRecord>* records) {
  records->clear();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return fail(ModelStatus::kMissing, path, "no such model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ModelStatus::kMissing, path, "cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  do {
    ModelRecord record;
    const ModelResult r = read_record(path, bytes, at, &record, &at);
    if (!r.ok()) {
      records->clear();
      return r;
    }
    records->push_back(std::move(record));
  } while (at < bytes.size());
  return {};
}

}  // namespace shelfplan::precondition
