#include "geometry/scene_yaml.h"

#include <cmath>

#include "geometry/catalogue.h"

namespace shelfplan {
namespace {
constexpr double kDeg = M_PI / 180.0;

ShelfWalls read_walls(const YamlMap& map) {
  ShelfWalls w{false, false, false, false};
  for (const YAML::Node& n : map.sequence("walls")) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "back")
      w.back = true;
    else if (s == "left")
      w.left = true;
    else if (s == "right")
      w.right = true;
    else if (s == "top")
      w.top = true;
    else
      fail_at(n, map.file(), map.field("walls"),
              "'" + s + "' is not one of: back, left, right, top");
  }
  return w;
}
}  // namespace

Shelf read_shelf(const YamlMap& map) {
  Shelf shelf;
  if (map.has("type") && map.has("walls")) map.fail("walls", "give either type or walls, not both");
  if (map.has("walls")) {
    shelf.type = "custom";
    shelf.walls = read_walls(map);
  } else {
    shelf.type = map.choice_or("type", "full", shelf_type_names());
    shelf.walls = walls_of_type(shelf.type);
  }
  if (map.has("inner_size")) shelf.inner_size = map.vec3("inner_size", {0.05, 5.0});
  shelf.wall_thickness = map.number_or("wall_thickness", shelf.wall_thickness, {0.001, 0.5});
  shelf.friction = map.number_or("friction", shelf.friction, {0.0, 5.0});
  map.finish();
  return shelf;
}

ObjectSpec read_object(const YamlMap& map) {
  ObjectSpec obj;
  const bool cat = map.has("catalogue"), prim = map.has("primitive");
  if (cat == prim) map.fail_here("give exactly one of 'catalogue' (a YCB name) or 'primitive'");
  if (cat) {
    obj.name = map.choice("catalogue", catalogue_names());
    const CatalogueEntry e = *find_catalogue_entry(obj.name);
    obj.primitive = e.primitive;
    obj.mass = e.mass;
  } else {
    const YamlMap p = map.map("primitive");
    obj.name = p.choice("type", {"cuboid", "cylinder"});
    const Range size{0.005, 2.0};
    if (obj.name == "cuboid") {
      const Eigen::Vector3d s = p.vec3("size", size);
      obj.primitive = Primitive::cuboid(s.x(), s.y(), s.z());
    } else {
      obj.primitive = Primitive::cylinder(p.number("radius", size), p.number("height", size));
    }
    p.finish();
  }
  if (map.has("scale")) {
    obj.scale = map.vec3("scale", {0.1, 10.0});
    if (obj.primitive.type == PrimitiveType::kCylinder &&
        std::abs(obj.scale.x() - obj.scale.y()) > 1e-12)
      map.fail("scale", "a cylinder's x and y scale must be equal (they scale its diameter)");
  }
  obj.primitive = scaled(obj.primitive, obj.scale);
  obj.mass = map.number_or("mass", obj.mass, {1e-3, 50.0});
  obj.friction = map.number_or("friction", obj.friction, {0.0, 5.0});
  map.finish();
  return obj;
}

Placement read_placement(const YamlMap& map, const Primitive& primitive) {
  Placement pl;
  const auto xy = map.numbers("position", 2, {-10, 10});
  pl.position = {xy[0], xy[1]};
  pl.yaw = map.number_or("yaw_deg", 0.0, {-360, 360}) * kDeg;
  pl.stable_pose = map.choice_or("stable_pose", "z-", primitive.stable_pose_names());
  map.finish();
  return pl;
}

Pose read_pose(const YamlMap& map) {
  const Eigen::Vector3d p = map.vec3("position", {-10, 10});
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (map.has("rpy_deg") && map.has("quaternion"))
    map.fail("quaternion", "give rpy_deg or quaternion, not both");
  if (map.has("rpy_deg")) {
    const Eigen::Vector3d r = map.vec3("rpy_deg", {-360, 360}) * kDeg;
    R = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  } else if (map.has("quaternion")) {
    const auto q = map.numbers("quaternion", 4, {-1.0000001, 1.0000001});
    Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (std::abs(quat.norm() - 1.0) > 1e-3)
      map.fail("quaternion", "must have unit norm [w, x, y, z]");
    R = quat.normalized().toRotationMatrix();
  }
  map.finish();
  return make_pose(p, R);
}

}  // namespace shelfplan
