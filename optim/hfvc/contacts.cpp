#include "optim/hfvc/contacts.h"

#include <cmath>
#include <cstdio>

#include "geometry/contact_grid.h"

namespace shelfplan {

const char* to_string(ContactMode mode) {
  switch (mode) {
    case ContactMode::kSticking:
      return "sticking";
    case ContactMode::kSliding:
      return "sliding";
    case ContactMode::kSeparating:
      return "separating";
  }
  return "separating";
}

std::vector<EnvironmentContact> find_environment_contacts(const Primitive& primitive,
                                                          const Pose& current, const Pose& subgoal,
                                                          const std::vector<Plane>& planes,
                                                          const ContactOptions& options) {
  std::vector<Eigen::Vector3d> samples = primitive.model_points();
  if (options.surface_grid)
    for (const SurfacePoint& s : contact_grid(primitive)) samples.push_back(s.point);

  std::vector<EnvironmentContact> out;
  for (const Plane& plane : planes) {
    for (const Eigen::Vector3d& p : samples) {
      const Eigen::Vector3d x = current * p;
      const double d = plane.signed_distance(x);
      if (d > options.contact_tolerance) continue;
      EnvironmentContact c;
      c.plane = plane.name;
      c.object_point = p;
      c.world_point = x;
      c.normal = plane.normal;
      c.distance = d;
      const Eigen::Vector3d x_sg = subgoal * p;
      c.subgoal_distance = plane.signed_distance(x_sg);
      c.displacement = x_sg - x;
      const Eigen::Vector3d in_plane = c.displacement - c.displacement.dot(c.normal) * c.normal;
      if (c.subgoal_distance - d > options.separation_tolerance)
        c.mode = ContactMode::kSeparating;
      else if (in_plane.norm() <= options.stick_tolerance)
        c.mode = ContactMode::kSticking;
      else
        c.mode = ContactMode::kSliding;
      out.push_back(std::move(c));
    }
  }
  return out;
}

HandContact HandContact::at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  HandContact h;
  h.point = point;
  h.normal = normal.normalized();
  return h;
}

HandContact HandContact::patch_at(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                  double radius, int count) {
  HandContact h = at(point, normal);
  for (int k = 0; k < count; ++k) {
    const double a = 2 * M_PI * k / count;
    h.patch.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
  }
  return h;
}

std::vector<Eigen::Vector3d> HandContact::points() const {
  if (patch.empty()) return {Eigen::Vector3d::Zero()};
  return patch;
}

Pose HandContact::object_from_hand() const {
  const Eigen::Vector3d z = -normal.normalized();
  int least = 0;
  z.cwiseAbs().minCoeff(&least);
  Eigen::Vector3d x = Eigen::Vector3d::Unit(least);
  x = (x - x.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return make_pose(point, R);
}

std::string hand_contact_obstruction(const HandContact& hand, const Pose& current,
                                     const std::vector<Plane>& planes, double tolerance) {
  const Pose world_from_hand = current * hand.object_from_hand();
  const Eigen::Vector3d outward = current.linear() * hand.normal;
  for (const Plane& plane : planes) {
    if (outward.dot(plane.normal) > -0.5) continue;  // the face does not face this plane
    for (const Eigen::Vector3d& p : hand.points()) {
      const Eigen::Vector3d x = world_from_hand * p;
      const double d = plane.signed_distance(x);
      if (d > tolerance) continue;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "the hand contact at (%.4f, %.4f, %.4f) m (world) is on a face that rests "
                    "on the %s (%.1f mm from it, face normal into it): the hand cannot reach it",
                    x.x(), x.y(), x.z(), plane.name.c_str(), 1e3 * d);
      return buf;
    }
  }
  return "";
}

}  // namespace shelfplan
