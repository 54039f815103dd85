#include "geometry/collision.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <memory>

namespace shelfplan {

CollisionSolid CollisionSolid::box(std::string name, const Pose& pose,
                                   const Eigen::Vector3d& size) {
  return {std::move(name), ShapeKind::kBox, pose, size};
}
CollisionSolid CollisionSolid::cylinder(std::string name, const Pose& pose, double radius,
                                        double height) {
  return {std::move(name), ShapeKind::kCylinder, pose, {2 * radius, 2 * radius, height}};
}
CollisionSolid CollisionSolid::capsule(std::string name, const Pose& pose, double radius,
                                       double segment_length) {
  return {std::move(name), ShapeKind::kCapsule, pose, {2 * radius, 2 * radius, segment_length}};
}

CollisionSolid primitive_shape(const Primitive& p, const Pose& pose, std::string name) {
  if (p.type == PrimitiveType::kCuboid) return CollisionSolid::box(std::move(name), pose, p.size);
  return CollisionSolid::cylinder(std::move(name), pose, p.radius(), p.height());
}

std::vector<CollisionSolid> shelf_shapes(const Shelf& shelf) {
  std::vector<CollisionSolid> out;
  for (const ShelfSlab& s : shelf.slabs()) {
    Pose pose = Pose::Identity();
    pose.translation() = s.center;
    out.push_back(CollisionSolid::box(s.name, pose, s.size));
  }
  return out;
}

Eigen::Vector3d GripperModel::finger_center(int side) const {
  const double y = (side > 0 ? 1.0 : -1.0) * (0.5 * opening + 0.5 * finger_size.y());
  return {0, y, finger_base_z() + 0.5 * finger_size.z()};
}
Eigen::Vector3d GripperModel::palm_size() const {
  return {palm_xy.x(), palm_xy.y(), flange_to_tcp + finger_base_z()};
}
Eigen::Vector3d GripperModel::palm_center() const {
  return {0, 0, 0.5 * (finger_base_z() - flange_to_tcp)};
}

std::vector<CollisionSolid> GripperModel::shapes(const Pose& tcp) const {
  auto at = [&](const Eigen::Vector3d& c) {
    Pose p = tcp;
    p.translation() = tcp * c;
    return p;
  };
  return {CollisionSolid::box("palm", at(palm_center()), palm_size()),
          CollisionSolid::box("finger_left", at(finger_center(+1)), finger_size),
          CollisionSolid::box("finger_right", at(finger_center(-1)), finger_size)};
}

namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const CollisionSolid& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case ShapeKind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(0.5 * s.size.x(), s.size.z());
    case ShapeKind::kCapsule:
      return std::make_shared<fcl::Capsuled>(0.5 * s.size.x(), s.size.z());
  }
  return nullptr;
}

struct FclObject {
  const CollisionSolid* shape;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

std::vector<FclObject> make_objects(const std::vector<CollisionSolid>& shapes) {
  std::vector<FclObject> out;
  out.reserve(shapes.size());
  for (const auto& s : shapes) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = s.pose.linear();
    tf.translation() = s.pose.translation();
    auto obj = std::make_unique<fcl::CollisionObjectd>(make_geometry(s), tf);
    obj->computeAABB();
    out.push_back({&s, std::move(obj)});
  }
  return out;
}

}  // namespace

CollisionResult check_collision(const std::vector<CollisionSolid>& a,
                                const std::vector<CollisionSolid>& b,
                                const CollisionRequest& request) {
  CollisionResult result;
  const auto oa = make_objects(a), ob = make_objects(b);
  // Contacts give the penetration depth; a few per pair are enough for the deepest one of
  // box-box manifolds (FCL reports a depth per contact point).
  fcl::CollisionRequestd creq(8, true);
  // Unsigned distance: FCL 0.7's signed distance (libccd EPA) asserts on exactly touching
  // shapes, and the penetration depth comes from collide() anyway.
  fcl::DistanceRequestd dreq(true);
  for (const auto& x : oa) {
    for (const auto& y : ob) {
      const bool aabb_overlap = x.object->getAABB().overlap(y.object->getAABB());
      if (!aabb_overlap && !request.compute_distance) continue;
      ++result.pairs_checked;
      bool touching = false;
      if (aabb_overlap) {
        fcl::CollisionResultd cres;
        fcl::collide(x.object.get(), y.object.get(), creq, cres);
        if (cres.isCollision()) {
          touching = true;
          double depth = 0;
          Eigen::Vector3d point = Eigen::Vector3d::Zero();
          for (size_t k = 0; k < cres.numContacts(); ++k) {
            const auto& c = cres.getContact(k);
            if (k == 0 || c.penetration_depth > depth) {
              depth = c.penetration_depth;
              point = c.pos;
            }
          }
          depth = std::max(depth, 0.0);
          result.penetration_depth = std::max(result.penetration_depth, depth);
          if (depth > request.contact_tolerance) result.in_collision = true;
          if (-depth < result.distance) {
            result.distance = -depth;
            result.shape_a = x.shape->name;
            result.shape_b = y.shape->name;
            result.point_a = result.point_b = point;
            result.points_known = true;
          }
        }
      }
      if (!touching && request.compute_distance) {
        fcl::DistanceResultd dres;
        fcl::distance(x.object.get(), y.object.get(), dreq, dres);
        // collide() found no contact, so the shapes at most touch; FCL answers -1 when its
        // distance test sees them overlapping by rounding: that is a distance of zero.
        const double d = std::max(dres.min_distance, 0.0);
        if (d < result.distance) {
          result.distance = d;
          result.shape_a = x.shape->name;
          result.shape_b = y.shape->name;
          result.points_known = dres.min_distance >= 0;
          result.point_a = dres.nearest_points[0];
          result.point_b = dres.nearest_points[1];
        }
      }
    }
  }
  return result;
}

CollisionResult check_object_shelf(const Shelf& shelf, const Primitive& primitive, const Pose& pose,
                                   const CollisionRequest& request) {
  return check_collision({primitive_shape(primitive, pose)}, shelf_shapes(shelf), request);
}

CollisionResult check_gripper_shelf(const Shelf& shelf, const GripperModel& gripper,
                                    const Pose& tcp, const CollisionRequest& request) {
  return check_collision(gripper.shapes(tcp), shelf_shapes(shelf), request);
}

CollisionResult check_gripper_object(const GripperModel& gripper, const Pose& tcp,
                                     const Primitive& primitive, const Pose& pose,
                                     const CollisionRequest& request) {
  return check_collision(gripper.shapes(tcp), {primitive_shape(primitive, pose)}, request);
}

}  // namespace shelfplan
