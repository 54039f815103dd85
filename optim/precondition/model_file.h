#pragma once
// The model file (`.spm`): a container of our own around torch's serialisation, so that a
// missing, truncated, corrupt or incompatible file is a clear status, never a crash.
//
//   offset  size  field
//   0       8     magic "SHPLPREC"
//   8       4     format version (uint32, little-endian) = kModelFileVersion
//   12      4     header length H (uint32)
//   16      8     weights length W (uint64)
//   24      H     header: JSON (variant, sizes, feature constants, normalisation, threshold,
//                 calibration, trained_on)
//   24+H    W     weights: torch::save archive of the network's parameters
//   24+H+W  8     FNV-1a 64 checksum of every byte of the record before it
//
// An ensemble is several such records back to back, one per member (a file of one record is a
// single model, as every file was before ensembles). Documented in docs/learning.md.
#include <string>
#include <vector>

#include "optim/precondition/precondition_model.h"

namespace shelfplan::precondition {

inline constexpr char kModelFileMagic[8] = {'S', 'H', 'P', 'L', 'P', 'R', 'E', 'C'};
inline constexpr uint32_t kModelFileVersion = 1;

// One member of a model file: its header and its torch weights.
struct ModelRecord {
  ModelInfo info;
  std::string weights;
};

// Writes every record through a temporary file and a rename.
ModelResult write_model_file(const std::string& path, const std::vector<ModelRecord>& records);
// Reads and checks every record but the weights themselves (torch checks those on load).
ModelResult read_model_file(const std::string& path, std::vector<ModelRecord>* records);

uint64_t fnv1a64(const char* data, size_t size);

}  // namespace shelfplan::precondition
