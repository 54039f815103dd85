#include "sim/grasp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/input_error.h"

namespace shelfplan {
namespace {

constexpr double kAxisTol = 1e-6;

std::string axis_name(const Eigen::Vector3d& v) {
  static const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (std::abs(std::abs(v[i]) - 1) < kAxisTol)
      return std::string(v[i] < 0 ? "-" : "+") + names[i];
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
  return buf;
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::abs(std::abs(a.dot(b)) - 1) < kAxisTol;
}

}  // namespace

bool make_grasp(const Primitive& prim, const Eigen::Vector3d& approach_in,
                const Eigen::Vector3d& closing_in, double depth, double offset,
                const GraspOptions& o, Grasp* grasp, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (approach_in.norm() < 1e-9 || closing_in.norm() < 1e-9)
    return fail("approach and closing must not be zero");
  const Eigen::Vector3d a = approach_in.normalized(), c = closing_in.normalized();
  if (std::abs(a.dot(c)) > 1e-6) return fail("approach and closing must be orthogonal");
  const Eigen::Vector3d x = c.cross(a);  // TCP x: the free axis along the pads' width
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  double width = 0, tip = 0;  // tip: TCP coordinate along the approach, from the centroid
  double free_half = prim.support(x);
  if (prim.type == PrimitiveType::kCuboid) {
    int axis = -1;
    for (int i = 0; i < 3; ++i)
      if (parallel(c, Eigen::Vector3d::Unit(i))) axis = i;
    if (axis < 0) return fail("closing axis is not normal to a pair of cuboid faces");
    width = prim.size[axis];
    // Where the pads' centre line (through the grasp centre, along the approach) enters and
    // leaves the box: depth is measured from the entry, and the tips stay short of the exit.
    const Eigen::Vector3d p0 = offset * x, h = prim.half_extents();
    auto exit = [&](const Eigen::Vector3d& dir) {
      double t = INFINITY;
      for (int i = 0; i < 3; ++i)
        if (std::abs(dir[i]) > 1e-12)
          t = std::min(t, (h[i] - (dir[i] > 0 ? p0[i] : -p0[i])) / std::abs(dir[i]));
      return t;
    };
    const double enter = exit(-a), leave = exit(a);
    if (!(enter > 0 && leave > 0)) return fail("offset puts the pads off the object");
    const double d = std::min(depth, enter + leave - o.tip_clearance);
    if (d < 0.002) return fail("object too thin along the approach for the fingertips");
    depth = d;
    tip = -enter + d;
  } else {
    const bool closing_axial = parallel(c, z);
    const bool closing_radial = std::abs(c.dot(z)) < kAxisTol;
    if (!closing_axial && !closing_radial)
      return fail("closing axis must be the cylinder's axis or across its diameter");
    const bool approach_axial = parallel(a, z), approach_radial = std::abs(a.dot(z)) < kAxisTol;
    if (closing_axial) {
      // Pads on the two rim faces; the hand comes from the side.
      width = prim.height();
      const double s = prim.radius();
      const double d = std::min(depth, 2 * s - o.tip_clearance);
      if (d < 0.002) return fail("cylinder too thin along the approach");
      depth = d;
      tip = -s + d;
    } else {
      width = 2 * prim.radius();
      if (approach_axial) {
        // Pads touch the side along lines at the ends of a diameter; any offset across the
        // diameter would make the pads meet the curved side off the antipodal chord.
        if (std::abs(offset) > 1e-12) return fail("offsets are not antipodal for axial grasps");
        const double s = 0.5 * prim.height();
        const double d = std::min(depth, 2 * s - o.tip_clearance);
        if (d < 0.002) return fail("cylinder too short for the fingertips");
        depth = d;
        tip = -s + d;
        free_half = 0;
      } else if (approach_radial) {
        // Flat pads touch the side on the chord through the axis: the tips must pass it.
        tip = o.cylinder_side_overshoot;
        depth = prim.radius() + tip;
      } else {
        // Tilted between the two, in the plane through the axis normal to the closing axis:
        // the pads still touch the side on the lines at the ends of the diameter along the
        // closing axis, and the cylinder's section in that plane is a 2R x h rectangle, so the
        // depth is measured as for a box. The tips reach at least the centre, so that the pads
        // cover the contact lines there.
        if (std::abs(offset) > 1e-12) return fail("offsets are not antipodal for tilted grasps");
        auto exit = [&](const Eigen::Vector3d& dir) {
          const double radial = dir.head<2>().norm(), axial = std::abs(dir.z());
          return std::min(radial > 1e-12 ? prim.radius() / radial : INFINITY,
                          axial > 1e-12 ? 0.5 * prim.height() / axial : INFINITY);
        };
        const double enter = exit(-a), leave = exit(a);
        tip = std::min(std::max(-enter + depth, o.tilted_tip_past_centre), leave - o.tip_clearance);
        if (tip < 0) return fail("cylinder too small for a tilted grasp's fingertips");
        depth = enter + tip;
        free_half = 0;
      }
    }
  }
  if (width > o.max_width) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "width %.3f m exceeds the hand's %.3f m", width, o.max_width);
    return fail(buf);
  }
  if (width < o.min_width) return fail("object too thin between the pads");
  if (std::abs(offset) > std::max(0.0, free_half - 0.5 * o.pad_width) + 1e-12)
    return fail("offset puts the pads off the object");
  Grasp g;
  g.approach = a;
  g.closing = c;
  g.width = width;
  g.depth = depth;
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = c;
  R.col(2) = a;
  g.object_T_tcp = make_pose(tip * a + offset * x, R);
  char buf[128];
  std::snprintf(buf, sizeof buf, "close %s, approach %s, offset %.3f", axis_name(c).c_str(),
                axis_name(a).c_str(), offset);
  g.label = buf;
  *grasp = g;
  return true;
}

std::vector<Grasp> antipodal_grasps(const Primitive& prim, const GraspOptions& o) {
  if (o.max_width <= o.min_width || o.depth <= 0 || o.cylinder_axial_angles < 1 ||
      o.cylinder_side_angles < 1 || !(o.cuboid_approach_step > 0.01))
    throw InputError(
        "", 0, 0, "grasp options",
        "need max_width > min_width, depth > 0, cuboid_approach_step > 0.01 and at least one "
        "angle per family");
  std::vector<Grasp> out;
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& c) {
    const double free_half = prim.support(c.cross(a).normalized());
    const double room = std::max(0.0, free_half - 0.5 * o.pad_width);
    std::vector<double> offsets;
    for (double f : o.lateral_offsets) {
      const double off = f * room;
      bool dup = false;
      for (double e : offsets) dup = dup || std::abs(e - off) < 1e-9;
      if (!dup) offsets.push_back(off);
    }
    for (double off : offsets)
      for (double roll : {1.0, -1.0}) {
        Grasp g;
        if (make_grasp(prim, a, roll * c, o.depth, off, o, &g, nullptr)) out.push_back(g);
      }
  };
  if (prim.type == PrimitiveType::kCuboid) {
    for (int i = 0; i < 3; ++i) {
      if (prim.size[i] > o.max_width || prim.size[i] < o.min_width) continue;
      const Eigen::Vector3d u = Eigen::Vector3d::Unit((i + 1) % 3);
      const Eigen::Vector3d v = Eigen::Vector3d::Unit((i + 2) % 3);
      const int n = std::max(1, static_cast<int>(std::lround(2 * M_PI / o.cuboid_approach_step)));
      for (int k = 0; k < n; ++k) {
        const double t = M_PI + 2 * M_PI * k / n;  // from -u
        Eigen::Vector3d a = std::cos(t) * u + std::sin(t) * v;
        for (int c = 0; c < 3; ++c)
          if (std::abs(a[c]) < 1e-12) a[c] = 0;
        add(a.normalized(), Eigen::Vector3d::Unit(i));
      }
    }
    return out;
  }
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (2 * prim.radius() <= o.max_width && 2 * prim.radius() >= o.min_width) {
    for (double s : {-1.0, 1.0})
      for (int k = 0; k < o.cylinder_axial_angles; ++k) {
        const double t = M_PI * k / o.cylinder_axial_angles;
        add(s * z, Eigen::Vector3d(std::cos(t), std::sin(t), 0));
      }
    for (int k = 0; k < o.cylinder_side_angles; ++k) {
      const double p = 2 * M_PI * k / o.cylinder_side_angles;
      const Eigen::Vector3d a(std::cos(p), std::sin(p), 0);
      add(a, z.cross(a));
    }
    // Tilted from either end of the axis towards either side of the closing axis.
    for (double tilt : o.cylinder_tilts)
      for (double s : {-1.0, 1.0})
        for (int k = 0; k < o.cylinder_axial_angles; ++k) {
          const double t = M_PI * k / o.cylinder_axial_angles;
          const Eigen::Vector3d c(std::cos(t), std::sin(t), 0), r = c.cross(z);
          for (double side : {-1.0, 1.0})
            add(std::cos(tilt) * s * z + std::sin(tilt) * side * r, c);
        }
  }
  if (prim.height() <= o.max_width && prim.height() >= o.min_width) {
    for (int k = 0; k < o.cylinder_side_angles; ++k) {
      const double p = 2 * M_PI * k / o.cylinder_side_angles;
      add(Eigen::Vector3d(std::cos(p), std::sin(p), 0), z);
    }
  }
  return out;
}

}  // namespace shelfplan
