// write_dataset: the layout of docs/data.md, written through a temporary file.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "geometry/segment_label.h"
#include "optim/precondition/dataset.h"
#include "optim/precondition/hdf5_columns.h"

namespace shelfplan {
namespace {

using h5::ColumnOptions;

void push_vec(std::vector<double>* out, const Eigen::Vector3d& v) {
  out->insert(out->end(), {v.x(), v.y(), v.z()});
}
void push_pose(std::vector<double>* out, const Pose& p) {
  double row[7];
  pose_to_row(p, row);
  out->insert(out->end(), row, row + 7);
}

void write_info(H5::H5File& file, const Dataset& d) {
  const DatasetInfo& i = d.info;
  h5::write_attribute(file, "format", std::string(kDatasetFormat));
  h5::write_attribute(file, "version", static_cast<uint64_t>(kDatasetVersion));
  h5::write_attribute(file, "seed", i.seed);
  h5::write_attribute(file, "scenes_total", i.scenes_total);
  h5::write_attribute(file, "shard_index", static_cast<uint64_t>(i.shard_index));
  h5::write_attribute(file, "shard_count", static_cast<uint64_t>(i.shard_count));
  h5::write_attribute(file, "scene_begin", i.scene_begin);
  h5::write_attribute(file, "scene_end", i.scene_end);
  h5::write_attribute(file, "per_scene", static_cast<uint64_t>(i.per_scene));
  h5::write_attribute(file, "generator", i.generator);
  h5::write_attribute(file, "scene_count", static_cast<uint64_t>(d.scenes.size()));
  h5::write_attribute(file, "execution_count", static_cast<uint64_t>(d.executions.size()));
}

void write_scenes(H5::Group& root, const std::vector<SceneRecord>& scenes, const ColumnOptions& o) {
  H5::Group g = h5::create_group(root, "scenes");
  std::vector<uint64_t> index, seed, point_offset{0}, plane_offset{0}, camera_offset{0};
  std::vector<std::string> shelf_type, object, region, stable, ttype, pstatus, ptype;
  std::vector<double> inner, wall, friction, scale, mass, tsize, tpose, psize, ppose;
  std::vector<uint8_t> near_wall, aligned;
  std::vector<uint32_t> hfvc, pick, total;
  for (const SceneRecord& s : scenes) {
    index.push_back(s.scene_index);
    seed.push_back(s.seed);
    shelf_type.push_back(s.shelf_type);
    push_vec(&inner, s.shelf_inner_size);
    wall.push_back(s.shelf_wall_thickness);
    friction.push_back(s.shelf_friction);
    object.push_back(s.object);
    push_vec(&scale, s.object_scale);
    mass.push_back(s.object_mass);
    region.push_back(s.region);
    near_wall.push_back(s.near_wall);
    aligned.push_back(s.axis_aligned);
    stable.push_back(s.stable_pose);
    ttype.push_back(to_string(s.true_primitive.type));
    push_vec(&tsize, s.true_primitive.size);
    push_pose(&tpose, s.true_pose);
    pstatus.push_back(s.perception_status);
    ptype.push_back(to_string(s.perceived_primitive.type));
    push_vec(&psize, s.perceived_primitive.size);
    push_pose(&ppose, s.perceived_pose);
    hfvc.push_back(s.hfvc_parameters);
    pick.push_back(s.pick_place_parameters);
    total.push_back(s.cloud_points_total);
    point_offset.push_back(point_offset.back() + s.points.size());
    plane_offset.push_back(plane_offset.back() + s.planes.size());
    camera_offset.push_back(camera_offset.back() + s.cameras.size());
  }
  h5::write_column(g, "scene_index", index, 0, o);
  h5::write_column(g, "seed", seed, 0, o);
  h5::write_coded(g, "shelf_type", shelf_type, o);
  h5::write_column(g, "shelf_inner_size", inner, 3, o);
  h5::write_column(g, "shelf_wall_thickness", wall, 0, o);
  h5::write_column(g, "shelf_friction", friction, 0, o);
  h5::write_coded(g, "object", object, o);
  h5::write_column(g, "object_scale", scale, 3, o);
  h5::write_column(g, "object_mass", mass, 0, o);
  h5::write_coded(g, "region", region, o);
  h5::write_column(g, "near_wall", near_wall, 0, o);
  h5::write_column(g, "axis_aligned", aligned, 0, o);
  h5::write_coded(g, "stable_pose", stable, o);
  h5::write_coded(g, "true_type", ttype, o);
  h5::write_column(g, "true_size", tsize, 3, o);
  h5::write_column(g, "true_pose", tpose, 7, o);
  h5::write_coded(g, "perception_status", pstatus, o);
  h5::write_coded(g, "perceived_type", ptype, o);
  h5::write_column(g, "perceived_size", psize, 3, o);
  h5::write_column(g, "perceived_pose", ppose, 7, o);
  h5::write_column(g, "hfvc_parameters", hfvc, 0, o);
  h5::write_column(g, "pick_place_parameters", pick, 0, o);
  h5::write_column(g, "cloud_points_total", total, 0, o);
  h5::write_column(g, "point_offset", point_offset, 0, o);
  h5::write_column(g, "plane_offset", plane_offset, 0, o);
  h5::write_column(g, "camera_offset", camera_offset, 0, o);
}

void write_clouds(H5::Group& root, const std::vector<SceneRecord>& scenes, const ColumnOptions& o) {
  H5::Group g = h5::create_group(root, "points");
  std::vector<float> xyz;
  std::vector<uint8_t> segment, truth, camera;
  for (const SceneRecord& s : scenes) {
    if (s.segment.size() != s.points.size() || s.truth_segment.size() != s.points.size() ||
        s.camera.size() != s.points.size())
      throw h5::FormatError("points: scene " + std::to_string(s.scene_index) +
                            " has per-point columns of different lengths");
    for (const auto& p : s.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    segment.insert(segment.end(), s.segment.begin(), s.segment.end());
    truth.insert(truth.end(), s.truth_segment.begin(), s.truth_segment.end());
    camera.insert(camera.end(), s.camera.begin(), s.camera.end());
  }
  std::vector<std::string> label_names;
  for (int l = 0; l < kSegmentLabelCount; ++l)
    label_names.push_back(to_string(static_cast<SegmentLabel>(l)));
  h5::write_column(g, "xyz", xyz, 3, o);
  h5::write_column(g, "segment", segment, 0, o);
  H5::DataSet seg = g.openDataSet("segment");
  h5::write_names_attribute(seg, label_names);
  h5::write_column(g, "truth_segment", truth, 0, o);
  H5::DataSet tseg = g.openDataSet("truth_segment");
  h5::write_names_attribute(tseg, label_names);
  h5::write_column(g, "camera", camera, 0, o);

  H5::Group pg = h5::create_group(root, "planes");
  std::vector<std::string> pname;
  std::vector<double> normal, offset;
  for (const SceneRecord& s : scenes)
    for (const PlaneRecord& p : s.planes) {
      pname.push_back(p.name);
      push_vec(&normal, p.normal);
      offset.push_back(p.offset);
    }
  h5::write_coded(pg, "name", pname, o);
  h5::write_column(pg, "normal", normal, 3, o);
  h5::write_column(pg, "offset", offset, 0, o);

  H5::Group cg = h5::create_group(root, "cameras");
  std::vector<std::string> cname;
  std::vector<double> pose, intr;
  std::vector<int32_t> size;
  for (const SceneRecord& s : scenes)
    for (const CameraRecord& c : s.cameras) {
      cname.push_back(c.name);
      push_pose(&pose, c.pose);
      size.insert(size.end(), {c.width, c.height});
      intr.insert(intr.end(), {c.fx, c.fy, c.cx, c.cy});
    }
  h5::write_coded(cg, "name", cname, o);
  h5::write_column(cg, "pose", pose, 7, o);
  h5::write_column(cg, "image_size", size, 2, o);
  h5::write_column(cg, "intrinsics", intr, 4, o);
}

// Only a run with repeats has the column (n x R), so other files are as they always were.
void write_repeat_labels(H5::Group& g, const Dataset& d, const ColumnOptions& o) {
  if (d.executions.empty() || d.executions.front().repeat_labels.empty()) return;
  const size_t r = d.executions.front().repeat_labels.size();
  std::vector<uint8_t> labels;
  for (const ExecutionRecord& e : d.executions) {
    if (e.repeat_labels.size() != r)
      throw h5::FormatError("executions/repeat_labels: " + std::to_string(e.repeat_labels.size()) +
                            " repeats in one row, " + std::to_string(r) + " in the first");
    labels.insert(labels.end(), e.repeat_labels.begin(), e.repeat_labels.end());
  }
  h5::write_column(g, "repeat_labels", labels, r, o);
}

void write_executions(H5::Group& root, const Dataset& d, const ColumnOptions& o) {
  H5::Group g = h5::create_group(root, "executions");
  std::vector<uint32_t> scene, faults;
  std::vector<int32_t> param;
  std::vector<std::string> skill, type, status, message;
  std::vector<double> cp, cn, subgoal, grasp, gw, gd, reached, add, add_start, up, sim;
  std::vector<uint8_t> label;
  std::map<std::string, int> fault_bit;
  std::vector<std::string> fault_names;
  for (const ExecutionRecord& e : d.executions) {
    if (e.scene >= d.scenes.size())
      throw h5::FormatError("executions/scene: " + std::to_string(e.scene) + " is not a scene row");
    scene.push_back(e.scene);
    skill.push_back(e.skill);
    param.push_back(e.parameter_index);
    type.push_back(e.type);
    push_vec(&cp, e.contact_point);
    push_vec(&cn, e.contact_normal);
    push_pose(&subgoal, e.subgoal);
    push_pose(&grasp, e.grasp);
    gw.push_back(e.grasp_width);
    gd.push_back(e.grasp_depth);
    label.push_back(e.label);
    status.push_back(e.status);
    uint32_t mask = 0;
    for (const std::string& f : e.faults) {
      auto [it, fresh] = fault_bit.emplace(f, static_cast<int>(fault_names.size()));
      if (fresh) {
        if (fault_names.size() == 32) throw h5::FormatError("executions/faults: over 32 kinds");
        fault_names.push_back(f);
      }
      mask |= 1u << it->second;
    }
    faults.push_back(mask);
    message.push_back(e.message);
    push_pose(&reached, e.reached_pose);
    add.push_back(e.add_to_subgoal);
    add_start.push_back(e.add_start_to_subgoal);
    up.push_back(e.up_axis_angle);
    sim.push_back(e.sim_time_s);
  }
  h5::write_column(g, "scene", scene, 0, o);
  h5::write_coded(g, "skill", skill, o);
  h5::write_column(g, "parameter_index", param, 0, o);
  h5::write_coded(g, "type", type, o);
  h5::write_column(g, "contact_point", cp, 3, o);
  h5::write_column(g, "contact_normal", cn, 3, o);
  h5::write_column(g, "subgoal", subgoal, 7, o);
  h5::write_column(g, "grasp", grasp, 7, o);
  h5::write_column(g, "grasp_width", gw, 0, o);
  h5::write_column(g, "grasp_depth", gd, 0, o);
  h5::write_column(g, "label", label, 0, o);
  h5::write_coded(g, "status", status, o);
  h5::write_column(g, "faults", faults, 0, o);
  H5::DataSet fds = g.openDataSet("faults");
  h5::write_names_attribute(fds, fault_names);
  h5::write_strings(g, "message", message, o);
  h5::write_column(g, "reached_pose", reached, 7, o);
  h5::write_column(g, "add_to_subgoal", add, 0, o);
  h5::write_column(g, "add_start_to_subgoal", add_start, 0, o);
  h5::write_column(g, "up_axis_angle", up, 0, o);
  h5::write_column(g, "sim_time_s", sim, 0, o);
  write_repeat_labels(g, d, o);
}

bool fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

void write_file(const std::string& path, const Dataset& d, const DatasetWriteOptions& options) {
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, false);  // the root group's times
  H5::FileCreatPropList create(fcpl);
  H5::FileAccPropList access;
  // The 1.10 format: checksummed metadata (corruption is detected on open), and fixed-size
  // chunked columns get a compact chunk index; under the 1.8 format each column's v1 B-tree
  // node took ~2.7 KB however few chunks it held, 72 % of a two-scene shard.
  access.setLibverBounds(H5F_LIBVER_V110, H5F_LIBVER_V110);
  H5::H5File file(path, H5F_ACC_EXCL, create, access);
  const ColumnOptions o{options.deflate_level, options.chunk_rows};
  write_info(file, d);
  H5::Group root = file.openGroup("/");
  write_scenes(root, d.scenes, o);
  write_clouds(root, d.scenes, o);
  write_executions(root, d, o);
  file.flush(H5F_SCOPE_GLOBAL);
  file.close();
}

}  // namespace

DatasetStatus write_dataset(const std::string& path, const Dataset& data,
                            const DatasetWriteOptions& options) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp =
      dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    if (!std::getenv("SHELFPLAN_HDF5_DEBUG")) H5::Exception::dontPrint();
    write_file(tmp.string(), data, options);
    if (!fsync_path(tmp.string(), O_RDONLY))
      throw std::runtime_error("fsync of " + tmp.string() + " failed");
    if (options.before_rename) options.before_rename();
    fs::rename(tmp, target);
    fsync_path(dir.string(), O_RDONLY | O_DIRECTORY);
  } catch (const H5::Exception& e) {
    fs::remove(tmp, ec);
    return {false, path + ": HDF5: " + e.getFuncName() + ": " + e.getDetailMsg()};
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    return {false, path + ": " + e.what()};
  }
  return {};
}

}  // namespace shelfplan
