// read_dataset: the layout of docs/data.md, validated column by column.
#include <filesystem>

#include "optim/precondition/dataset.h"
#include "optim/precondition/hdf5_columns.h"

namespace shelfplan {
namespace {

using h5::FormatError;

Eigen::Vector3d vec_at(const std::vector<double>& v, size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
Pose pose_at(const std::vector<double>& v, size_t i) { return pose_from_row(&v[7 * i]); }

PrimitiveType primitive_type(const std::string& s, const std::string& field) {
  if (s == to_string(PrimitiveType::kCuboid)) return PrimitiveType::kCuboid;
  if (s == to_string(PrimitiveType::kCylinder)) return PrimitiveType::kCylinder;
  throw FormatError(field + ": unknown primitive type '" + s + "'");
}

DatasetInfo read_info(const H5::H5File& file, uint64_t* scenes, uint64_t* executions) {
  const std::string format = h5::read_string_attribute(file, "format");
  if (format != kDatasetFormat)
    throw FormatError("attribute 'format' is '" + format + "', expected '" + kDatasetFormat + "'");
  const uint64_t version = h5::read_u64_attribute(file, "version");
  if (version != static_cast<uint64_t>(kDatasetVersion))
    throw FormatError("attribute 'version' is " + std::to_string(version) + ", this build reads " +
                      std::to_string(kDatasetVersion));
  DatasetInfo i;
  i.seed = h5::read_u64_attribute(file, "seed");
  i.scenes_total = h5::read_u64_attribute(file, "scenes_total");
  i.shard_index = static_cast<uint32_t>(h5::read_u64_attribute(file, "shard_index"));
  i.shard_count = static_cast<uint32_t>(h5::read_u64_attribute(file, "shard_count"));
  i.scene_begin = h5::read_u64_attribute(file, "scene_begin");
  i.scene_end = h5::read_u64_attribute(file, "scene_end");
  i.per_scene = static_cast<uint32_t>(h5::read_u64_attribute(file, "per_scene"));
  i.generator = h5::read_string_attribute(file, "generator");
  if (scenes) *scenes = h5::read_u64_attribute(file, "scene_count");
  if (executions) *executions = h5::read_u64_attribute(file, "execution_count");
  if (i.shard_count == 0 || i.shard_index >= i.shard_count)
    throw FormatError("attribute 'shard_index' " + std::to_string(i.shard_index) +
                      " is not below shard_count " + std::to_string(i.shard_count));
  if (i.scene_begin > i.scene_end || i.scene_end > i.scenes_total)
    throw FormatError("attributes scene_begin/scene_end/scenes_total are inconsistent");
  return i;
}

std::vector<uint64_t> read_offsets(const H5::Group& g, const std::string& name, size_t n,
                                   uint64_t total) {
  std::vector<uint64_t> off = h5::read_column<uint64_t>(g, name, 0, n + 1);
  if (off[0] != 0 || off[n] != total)
    throw FormatError("scenes/" + name + ": does not span 0.." + std::to_string(total));
  for (size_t i = 0; i < n; ++i)
    if (off[i + 1] < off[i]) throw FormatError("scenes/" + name + ": decreasing");
  return off;
}

void read_scenes(const H5::H5File& file, size_t n, bool clouds, std::vector<SceneRecord>* out) {
  const H5::Group g = file.openGroup("scenes");
  const auto index = h5::read_column<uint64_t>(g, "scene_index", 0, n);
  const auto seed = h5::read_column<uint64_t>(g, "seed", 0, n);
  const auto shelf_type = h5::read_coded(g, "shelf_type", n);
  const auto inner = h5::read_column<double>(g, "shelf_inner_size", 3, n);
  const auto wall = h5::read_column<double>(g, "shelf_wall_thickness", 0, n);
  const auto friction = h5::read_column<double>(g, "shelf_friction", 0, n);
  const auto object = h5::read_coded(g, "object", n);
  const auto scale = h5::read_column<double>(g, "object_scale", 3, n);
  const auto mass = h5::read_column<double>(g, "object_mass", 0, n);
  const auto region = h5::read_coded(g, "region", n);
  const auto near_wall = h5::read_column<uint8_t>(g, "near_wall", 0, n);
  const auto aligned = h5::read_column<uint8_t>(g, "axis_aligned", 0, n);
  const auto stable = h5::read_coded(g, "stable_pose", n);
  const auto ttype = h5::read_coded(g, "true_type", n);
  const auto tsize = h5::read_column<double>(g, "true_size", 3, n);
  const auto tpose = h5::read_column<double>(g, "true_pose", 7, n);
  const auto pstatus = h5::read_coded(g, "perception_status", n);
  const auto ptype = h5::read_coded(g, "perceived_type", n);
  const auto psize = h5::read_column<double>(g, "perceived_size", 3, n);
  const auto ppose = h5::read_column<double>(g, "perceived_pose", 7, n);
  const auto hfvc = h5::read_column<uint32_t>(g, "hfvc_parameters", 0, n);
  const auto pick = h5::read_column<uint32_t>(g, "pick_place_parameters", 0, n);
  const auto total = h5::read_column<uint32_t>(g, "cloud_points_total", 0, n);
  out->resize(n);
  for (size_t i = 0; i < n; ++i) {
    SceneRecord& s = (*out)[i];
    s.scene_index = index[i];
    s.seed = seed[i];
    s.shelf_type = shelf_type[i];
    s.shelf_inner_size = vec_at(inner, i);
    s.shelf_wall_thickness = wall[i];
    s.shelf_friction = friction[i];
    s.object = object[i];
    s.object_scale = vec_at(scale, i);
    s.object_mass = mass[i];
    s.region = region[i];
    s.near_wall = near_wall[i] != 0;
    s.axis_aligned = aligned[i] != 0;
    s.stable_pose = stable[i];
    s.true_primitive.type = primitive_type(ttype[i], "scenes/true_type");
    s.true_primitive.size = vec_at(tsize, i);
    s.true_pose = pose_at(tpose, i);
    s.perception_status = pstatus[i];
    s.perceived_primitive.type = primitive_type(ptype[i], "scenes/perceived_type");
    s.perceived_primitive.size = vec_at(psize, i);
    s.perceived_pose = pose_at(ppose, i);
    s.hfvc_parameters = hfvc[i];
    s.pick_place_parameters = pick[i];
    s.cloud_points_total = total[i];
  }
  // Planes are small and the planner-side users need them; clouds are the bulk.
  const H5::Group pg = file.openGroup("planes");
  const size_t np = h5::column_rows(pg, "offset", 0);
  const auto poff = read_offsets(g, "plane_offset", n, np);
  const auto pname = h5::read_coded(pg, "name", np);
  const auto normal = h5::read_column<double>(pg, "normal", 3, np);
  const auto offset = h5::read_column<double>(pg, "offset", 0, np);
  for (size_t i = 0; i < n; ++i)
    for (uint64_t k = poff[i]; k < poff[i + 1]; ++k)
      (*out)[i].planes.push_back({pname[k], vec_at(normal, k), offset[k]});
  if (!clouds) return;

  const H5::Group cg = file.openGroup("cameras");
  const size_t nc = h5::column_rows(cg, "pose", 7);
  const auto coff = read_offsets(g, "camera_offset", n, nc);
  const auto cname = h5::read_coded(cg, "name", nc);
  const auto cpose = h5::read_column<double>(cg, "pose", 7, nc);
  const auto csize = h5::read_column<int32_t>(cg, "image_size", 2, nc);
  const auto intr = h5::read_column<double>(cg, "intrinsics", 4, nc);
  for (size_t i = 0; i < n; ++i)
    for (uint64_t k = coff[i]; k < coff[i + 1]; ++k) {
      CameraRecord c;
      c.name = cname[k];
      c.pose = pose_at(cpose, k);
      c.width = csize[2 * k];
      c.height = csize[2 * k + 1];
      c.fx = intr[4 * k];
      c.fy = intr[4 * k + 1];
      c.cx = intr[4 * k + 2];
      c.cy = intr[4 * k + 3];
      (*out)[i].cameras.push_back(c);
    }

  const H5::Group ptg = file.openGroup("points");
  const size_t npt = h5::column_rows(ptg, "xyz", 3);
  const auto off = read_offsets(g, "point_offset", n, npt);
  const auto xyz = h5::read_column<float>(ptg, "xyz", 3, npt);
  const auto segment = h5::read_column<uint8_t>(ptg, "segment", 0, npt);
  const auto truth = h5::read_column<uint8_t>(ptg, "truth_segment", 0, npt);
  const auto camera = h5::read_column<uint8_t>(ptg, "camera", 0, npt);
  for (size_t i = 0; i < n; ++i) {
    SceneRecord& s = (*out)[i];
    const size_t b = off[i], e = off[i + 1];
    s.points.reserve(e - b);
    for (size_t k = b; k < e; ++k) {
      s.points.emplace_back(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
      if (camera[k] >= s.cameras.size())
        throw FormatError("points/camera[" + std::to_string(k) + "]: camera " +
                          std::to_string(camera[k]) + " of a scene with " +
                          std::to_string(s.cameras.size()));
    }
    s.segment.assign(segment.begin() + b, segment.begin() + e);
    s.truth_segment.assign(truth.begin() + b, truth.begin() + e);
    s.camera.assign(camera.begin() + b, camera.begin() + e);
  }
}

// The optional n x R column of gen-data --repeats (empty vectors without it).
void read_repeat_labels(const H5::Group& g, size_t n, std::vector<ExecutionRecord>* out) {
  if (!g.nameExists("repeat_labels")) return;
  const H5::DataSpace space = g.openDataSet("repeat_labels").getSpace();
  hsize_t dims[2] = {0, 0};
  if (space.getSimpleExtentNdims() != 2)
    throw FormatError("executions/repeat_labels: expected a 2-D column (executions x repeats)");
  space.getSimpleExtentDims(dims);
  const size_t r = dims[1];
  if (r == 0) throw FormatError("executions/repeat_labels: 0 repeats");
  const auto labels = h5::read_column<uint8_t>(g, "repeat_labels", r, n);
  for (size_t i = 0; i < n; ++i)
    (*out)[i].repeat_labels.assign(labels.begin() + i * r, labels.begin() + (i + 1) * r);
}

void read_executions(const H5::H5File& file, size_t n, size_t scenes,
                     std::vector<ExecutionRecord>* out) {
  const H5::Group g = file.openGroup("executions");
  const auto scene = h5::read_column<uint32_t>(g, "scene", 0, n);
  const auto skill = h5::read_coded(g, "skill", n);
  const auto param = h5::read_column<int32_t>(g, "parameter_index", 0, n);
  const auto type = h5::read_coded(g, "type", n);
  const auto cp = h5::read_column<double>(g, "contact_point", 3, n);
  const auto cn = h5::read_column<double>(g, "contact_normal", 3, n);
  const auto subgoal = h5::read_column<double>(g, "subgoal", 7, n);
  const auto grasp = h5::read_column<double>(g, "grasp", 7, n);
  const auto gw = h5::read_column<double>(g, "grasp_width", 0, n);
  const auto gd = h5::read_column<double>(g, "grasp_depth", 0, n);
  const auto label = h5::read_column<uint8_t>(g, "label", 0, n);
  const auto status = h5::read_coded(g, "status", n);
  const auto faults = h5::read_column<uint32_t>(g, "faults", 0, n);
  std::vector<std::string> fault_names;
  try {
    fault_names = h5::read_names_attribute(g.openDataSet("faults"));
  } catch (const FormatError& e) {
    throw FormatError(std::string("executions/faults: ") + e.what());
  }
  const auto message = h5::read_strings(g, "message", n);
  const auto reached = h5::read_column<double>(g, "reached_pose", 7, n);
  const auto add = h5::read_column<double>(g, "add_to_subgoal", 0, n);
  const auto add_start = h5::read_column<double>(g, "add_start_to_subgoal", 0, n);
  const auto up = h5::read_column<double>(g, "up_axis_angle", 0, n);
  const auto sim = h5::read_column<double>(g, "sim_time_s", 0, n);
  out->resize(n);
  for (size_t i = 0; i < n; ++i) {
    ExecutionRecord& e = (*out)[i];
    if (scene[i] >= scenes)
      throw FormatError("executions/scene[" + std::to_string(i) + "]: " + std::to_string(scene[i]) +
                        " is not one of the " + std::to_string(scenes) + " scenes");
    e.scene = scene[i];
    e.skill = skill[i];
    e.parameter_index = param[i];
    e.type = type[i];
    e.contact_point = vec_at(cp, i);
    e.contact_normal = vec_at(cn, i);
    e.subgoal = pose_at(subgoal, i);
    e.grasp = pose_at(grasp, i);
    e.grasp_width = gw[i];
    e.grasp_depth = gd[i];
    e.label = label[i] != 0;
    e.status = status[i];
    for (size_t b = 0; b < 32; ++b)
      if (faults[i] >> b & 1u) {
        if (b >= fault_names.size())
          throw FormatError("executions/faults[" + std::to_string(i) + "]: bit " +
                            std::to_string(b) + " has no name");
        e.faults.push_back(fault_names[b]);
      }
    e.message = message[i];
    e.reached_pose = pose_at(reached, i);
    e.add_to_subgoal = add[i];
    e.add_start_to_subgoal = add_start[i];
    e.up_axis_angle = up[i];
    e.sim_time_s = sim[i];
  }
  read_repeat_labels(g, n, out);
}

template <typename F>
DatasetStatus guarded(const std::string& path, F&& body) {
  if (!std::filesystem::is_regular_file(path)) return {false, path + ": no such file"};
  try {
    H5::Exception::dontPrint();
    body();
  } catch (const FormatError& e) {
    return {false, path + ": " + e.what()};
  } catch (const H5::Exception& e) {
    // Truncated files, bad checksums and missing groups end up here.
    return {false, path + ": not a readable shelfplan dataset (HDF5: " + e.getFuncName() + ": " +
                       e.getDetailMsg() + ")"};
  }
  return {};
}

}  // namespace

DatasetStatus read_dataset_info(const std::string& path, DatasetInfo* info) {
  return guarded(path, [&] {
    const H5::H5File file(path, H5F_ACC_RDONLY);
    *info = read_info(file, nullptr, nullptr);
  });
}

DatasetStatus read_dataset(const std::string& path, Dataset* data,
                           const DatasetReadOptions& options) {
  Dataset d;
  const DatasetStatus st = guarded(path, [&] {
    const H5::H5File file(path, H5F_ACC_RDONLY);
    uint64_t scenes = 0, executions = 0;
    d.info = read_info(file, &scenes, &executions);
    read_scenes(file, scenes, options.clouds, &d.scenes);
    read_executions(file, executions, scenes, &d.executions);
  });
  if (st.ok) *data = std::move(d);
  return st;
}

}  // namespace shelfplan
