#include "optim/precondition/model_options.h"

#include "optim/precondition/precondition_model.h"
#include "shelfplan/source_dir.h"

namespace shelfplan::precondition {

const char* to_string(ModelVariant variant) {
  switch (variant) {
    case ModelVariant::kFull:
      return "full";
    case ModelVariant::kNoParams:
      return "no-params";
    case ModelVariant::kDyn:
      return "dyn";
  }
  return "?";
}

std::optional<ModelVariant> parse_variant(const std::string& name) {
  for (ModelVariant v : {ModelVariant::kFull, ModelVariant::kNoParams, ModelVariant::kDyn})
    if (name == to_string(v)) return v;
  return std::nullopt;
}

std::string ModelSizes::validate() const {
  const auto positive = [](int v) { return v >= 1 && v <= 4096; };
  if (!positive(object_points) || !positive(environment_points))
    return "object_points and environment_points must be in [1, 4096]";
  if (!positive(centers) || centers > object_points || centers > environment_points)
    return "centers must be in [1, min(object_points, environment_points)]";
  if (!positive(neighbours) || neighbours > object_points || neighbours > environment_points)
    return "neighbours must be in [1, min(object_points, environment_points)]";
  if (!positive(point_width) || !positive(group_width) || !positive(center_width) ||
      !positive(global_width) || head_width < 2 || head_width > 4096)
    return "widths must be in [1, 4096] (head_width >= 2)";
  return "";
}

std::string check_variant_sizes(ModelVariant variant, const ModelSizes& sizes) {
  if (sizes.joint_cloud && variant == ModelVariant::kDyn)
    return "joint_cloud works with the full and no-params variants only (the dyn head's targets "
           "are the object's points)";
  return "";
}

const char* to_string(ModelStatus status) {
  switch (status) {
    case ModelStatus::kOk:
      return "ok";
    case ModelStatus::kMissing:
      return "missing";
    case ModelStatus::kTruncated:
      return "truncated";
    case ModelStatus::kBadMagic:
      return "bad_magic";
    case ModelStatus::kBadVersion:
      return "bad_version";
    case ModelStatus::kBadChecksum:
      return "bad_checksum";
    case ModelStatus::kIncompatible:
      return "incompatible";
    case ModelStatus::kBadInput:
      return "bad_input";
    case ModelStatus::kNotLoaded:
      return "not_loaded";
  }
  return "?";
}

std::string default_model_path() {
  return std::string(SHELFPLAN_SOURCE_DIR) + "/models/hfvc_precondition.spm";
}

}  // namespace shelfplan::precondition
