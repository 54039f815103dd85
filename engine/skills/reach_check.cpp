#include "engine/skills/reach_check.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "sim/hfvc_approach.h"
#include "sim/panda.h"
#include "sim/skill_runner.h"

namespace shelfplan {
namespace {

const char* const kHandLinks[] = {"panda_link7", "panda_hand", "panda_leftfinger",
                                  "panda_rightfinger"};

CollisionSolid to_solid(const CollisionShape& c, const std::string& name, const Pose& pose) {
  switch (c.type) {
    case CollisionShape::Type::kBox:
      return CollisionSolid::box(name, pose, c.size);
    case CollisionShape::Type::kCylinder:
      return CollisionSolid::cylinder(name, pose, c.size.x(), c.size.z());
    case CollisionShape::Type::kSphere:
      return CollisionSolid::capsule(name, pose, c.size.x(), 0);
  }
  return CollisionSolid::box(name, pose, c.size);
}

Eigen::VectorXd posture_with_fingers(double per_finger) {
  Eigen::VectorXd q = panda_ready_posture();
  q[panda::kFingerDof0] = q[panda::kFingerDof1] = per_finger;
  return q;
}

}  // namespace

std::vector<Pose> precontact_hand_poses(const Eigen::Vector3d& point, const Eigen::Vector3d& n,
                                        double offset, double max_tilt) {
  // The skill's own approach directions (sim/hfvc_approach.h), in the same order.
  const Eigen::Vector3d a = -n.normalized();
  std::vector<Pose> out;
  for (const HandAxis& h : hfvc_hand_axes(n, max_tilt)) {
    const Eigen::Vector3d& d = h.axis;
    for (int roll = 0; roll < 4; ++roll) {
      Pose T = Pose::Identity();
      T.linear() = frame_from_z(d, roll * M_PI / 2);
      T.translation() = point - offset * a;
      out.push_back(T);
    }
  }
  return out;
}

HandShapes::HandShapes(const RobotModel& model, double per_finger) {
  const int tcp = model.link_index(panda::kTcpLink);
  if (tcp < 0) return;
  const std::vector<Pose> T =
      model.forward_kinematics(Pose::Identity(), posture_with_fingers(per_finger));
  const Pose tcp_inv = T[static_cast<size_t>(tcp)].inverse();
  for (const char* name : kHandLinks) {
    const int l = model.link_index(name);
    if (l < 0) continue;
    const bool finger = std::string(name).find("finger") != std::string::npos;
    for (const CollisionShape& c : model.link(l).collisions)
      local_.push_back({to_solid(c, name, tcp_inv * T[static_cast<size_t>(l)] * c.origin), finger});
  }
}

std::vector<CollisionSolid> HandShapes::at(const Pose& tcp, bool fingers) const {
  std::vector<CollisionSolid> out;
  out.reserve(local_.size());
  for (const Local& l : local_) {
    if (l.finger && !fingers) continue;
    CollisionSolid s = l.solid;
    s.pose = tcp * l.solid.pose;
    out.push_back(std::move(s));
  }
  return out;
}

ReachChecker::ReachChecker(const SkillContext& context, const ReachOptions& reach,
                           const IkOptions& ik)
    : context_(context),
      model_(context.robot ? context.robot : &panda_model()),
      reach_(reach),
      ik_(ik),
      tcp_link_(model_->link_index(panda::kTcpLink)),
      closed_(*model_, 0.0),
      open_(*model_, panda::kFingerMax) {
  shelf_ = shelf_shapes(context.shelf);
  object_ = {primitive_shape(context.primitive, context.object_pose)};
  ObjectSpec spec;
  spec.primitive = context.primitive;
  checker_ = std::make_unique<CollisionChecker>(*model_, context.robot_base, context.shelf, spec,
                                                context.object_pose);
  ik_.seeds = reach.ik_seeds;
  ik_.abandon_stalled_starts = reach.abandon_stalled_ik_starts;
  ik_.random_seed = 1;
  // Joint 2's axis passes through link 2's origin; from there to link 7's origin the arm is at
  // most as long as the sum of the joint offsets in between.
  const std::vector<Pose> T = model_->forward_kinematics(context.robot_base, panda_ready_posture());
  const int l2 = model_->link_index("panda_link2"), l7 = model_->link_index("panda_link7");
  if (l2 >= 0 && l7 >= 0 && tcp_link_ >= 0) {
    shoulder_ = T[static_cast<size_t>(l2)].translation();
    double sum = 0;
    for (int l = l7; l != l2 && l >= 0; l = model_->link(l).parent)
      sum += model_->link(l).joint_origin.translation().norm();
    reach_bound_ = sum + 1e-3;
    link7_in_tcp_ =
        T[static_cast<size_t>(tcp_link_)].inverse() * T[static_cast<size_t>(l7)].translation();
  }
}

ReachChecker::~ReachChecker() = default;

bool ReachChecker::hand_free(const Pose& tcp, const HandShapes& hand, bool with_object,
                             bool fingers) const {
  CollisionRequest req;
  req.compute_distance = false;
  const std::vector<CollisionSolid> h = hand.at(tcp, fingers);
  if (check_collision(h, shelf_, req).in_collision) return false;
  return !with_object || !check_collision(h, object_, req).in_collision;
}

bool ReachChecker::entry_free(const Pose& tcp, const HandShapes& hand, bool with_object) const {
  // SkillRunner::plan_approach: the same orientation in front of the opening, then straight in.
  const double front = -context_.shelf.depth() / 2 - reach_.entry_clearance;
  const double x0 = std::min(tcp.translation().x(), front);
  const double len = tcp.translation().x() - x0;
  const int steps = static_cast<int>(std::ceil(len / reach_.entry_step));
  for (int k = 1; k < steps; ++k) {  // k = 0 is outside the shelf, k = steps the goal
    Pose T = tcp;
    T.translation().x() = x0 + len * k / steps;
    if (!hand_free(T, hand, with_object, true)) return false;
  }
  return true;
}

bool ReachChecker::within_reach(const Pose& tcp) const {
  return (tcp * link7_in_tcp_ - shoulder_).norm() <= reach_bound_;
}

ReachStatus ReachChecker::solve(const Pose& tcp, double per_finger, int mode, double finger_margin,
                                Eigen::VectorXd* q) {
  if (tcp_link_ < 0 || !within_reach(tcp)) return ReachStatus::kUnreachable;
  const double m = reach_.collision_margin;
  const CollisionChecker& c = *checker_;
  std::function<bool(const Eigen::VectorXd&)> accept;
  if (mode == 0) {
    accept = [&](const Eigen::VectorXd& x) { return !c.check(x, m, true).collides; };
  } else if (mode == 1) {
    accept = [&](const Eigen::VectorXd& x) {
      return !c.check(x, m, true, false).collides && !c.check(x, finger_margin, true).collides;
    };
  } else {
    accept = [&](const Eigen::VectorXd& x) { return !c.check(x, m, false).collides; };
  }
  const Eigen::VectorXd posture = posture_with_fingers(per_finger);
  ++ik_calls_;
  const IkResult r =
      solve_ik(*model_, context_.robot_base, tcp_link_, tcp, posture, posture, ik_, accept);
  if (r.ok()) {
    if (q) *q = r.q;
    return ReachStatus::kOk;
  }
  return r.status == IkStatus::kRejected ? ReachStatus::kCollides : ReachStatus::kUnreachable;
}

namespace {

// The order in which pre-contact poses go to IK: roll 0 of every hand axis (straight, then
// tilted), then roll 90 deg of every axis, then 180 and 270 (the same hand shapes as 0 and 90,
// only joint 7 differs). IK tries are capped (ReachOptions::max_ik_poses), and the generation
// order (axis by axis, four rolls each) spent the first four on the straight axis, which the
// arm cannot reach under a top wall: with 4 tries no top contact of a thin box was found.
std::vector<size_t> ik_order(size_t n) {
  std::vector<size_t> order;
  order.reserve(n);
  for (size_t roll = 0; roll < 4; ++roll)
    for (size_t i = roll; i < n; i += 4) order.push_back(i);
  return order;
}

}  // namespace

ReachStatus ReachChecker::precontact(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                     Eigen::VectorXd* q, std::vector<Pose>* free_poses) {
  const std::vector<Pose> poses =
      precontact_hand_poses(point, normal, reach_.precontact_offset, reach_.max_approach_tilt);
  bool any_free = false, any_rejected = false;
  int tried = 0;
  bool solved = false;
  // The solved pose first, then free poses IK has not ruled out (for the carried-hand check).
  std::vector<Pose> free;
  const size_t keep = free_poses ? static_cast<size_t>(std::max(0, reach_.max_carried_poses)) : 0;
  // Poses come in fours (rolls 0, 90, 180, 270 deg of one hand axis). Rolls 180 deg apart differ
  // only in joint 7, so when the arm collided at roll r it collides at r + 180 too: skip it.
  std::vector<ReachStatus> status(poses.size(), ReachStatus::kUnreachable);
  for (const size_t i : ik_order(poses.size())) {
    if (solved && free.size() >= keep) break;
    const Pose& T = poses[i];
    if (!hand_free(T, closed_, true, true) || !entry_free(T, closed_, true)) {
      status[i] = ReachStatus::kCollides;
      continue;
    }
    any_free = true;
    const bool skip = i % 4 >= 2 && status[i - 2] == ReachStatus::kCollides;
    if (!solved && !skip && tried < reach_.max_ik_poses) {
      ++tried;
      status[i] = solve(T, 0.0, 0, 0, q);
      if (status[i] == ReachStatus::kOk) {
        solved = true;
        free.insert(free.begin(), T);
        continue;
      }
      any_rejected = any_rejected || status[i] == ReachStatus::kCollides;
    } else if (!skip && free.size() < keep) {
      free.push_back(T);
    }
  }
  if (free.size() > keep) free.resize(keep);
  if (free_poses) *free_poses = free;
  if (solved) return ReachStatus::kOk;
  if (!any_free || any_rejected) return ReachStatus::kCollides;
  return ReachStatus::kUnreachable;
}

ReachStatus ReachChecker::grasp(const Pose& pregrasp_tcp, const Pose& grasp_tcp,
                                double finger_margin, Eigen::VectorXd* q) {
  if (!hand_free(pregrasp_tcp, open_, true, true) || !entry_free(pregrasp_tcp, open_, true) ||
      !hand_free(grasp_tcp, open_, true, true))
    return ReachStatus::kCollides;
  return solve(grasp_tcp, panda::kFingerMax, 1, finger_margin, q);
}

namespace {

// Bit patterns, so that a memo hit is the same input to the last bit (-0.0 is not 0.0).
void append_bits(const double* x, size_t n, std::vector<uint64_t>* out) {
  for (size_t i = 0; i < n; ++i) {
    uint64_t b;
    std::memcpy(&b, x + i, sizeof b);
    out->push_back(b);
  }
}

struct PlaceMemo {
  std::vector<uint64_t> signature;
  std::map<std::vector<uint64_t>, std::pair<ReachStatus, Eigen::VectorXd>> results;
};

// One per thread, like primitive_data: the planner's expansions of one call share it.
PlaceMemo& place_memo() {
  thread_local PlaceMemo memo;
  return memo;
}

}  // namespace

// What place() depends on besides its two poses: the shelf, the robot's base, the margin and the
// IK options (the robot is the default Panda's one model). Not the object's pose: the held
// object is left out of its checks.
std::vector<uint64_t> ReachChecker::place_signature() const {
  static_assert(sizeof(IkOptions) == 104, "a new IkOptions field: add it to the place signature");
  std::vector<uint64_t> sig;
  append_bits(context_.robot_base.data(), 16, &sig);
  for (const ShelfSlab& slab : context_.shelf.slabs()) {
    append_bits(slab.center.data(), 3, &sig);
    append_bits(slab.size.data(), 3, &sig);
  }
  const double numbers[] = {reach_.collision_margin, ik_.rotation_weight,    ik_.posture_weight,
                            ik_.limit_margin,        ik_.position_tolerance, ik_.rotation_tolerance,
                            ik_.stall_far_factor,    ik_.stall_min_decrease};
  append_bits(numbers, sizeof numbers / sizeof numbers[0], &sig);
  for (const int64_t k : {int64_t{ik_.num_dofs}, int64_t{ik_.seeds}, int64_t{ik_.max_iterations},
                          int64_t{ik_.stall_iterations}, int64_t{ik_.abandon_stalled_starts},
                          int64_t{ik_.local_first}})
    sig.push_back(static_cast<uint64_t>(k));
  sig.push_back(ik_.random_seed);
  return sig;
}

ReachStatus ReachChecker::place(const Pose& place_tcp, const Pose& post_tcp, Eigen::VectorXd* q) {
  // A caller's own robot model could be another one at the same address later: not memoized.
  if (!reach_.memoize_place || model_ != &panda_model())
    return place_uncached(place_tcp, post_tcp, q);
  if (place_signature_.empty()) place_signature_ = place_signature();
  PlaceMemo& memo = place_memo();
  if (memo.signature != place_signature_ || memo.results.size() >= kPlaceMemoCapacity) {
    memo.results.clear();
    memo.signature = place_signature_;
  }
  std::vector<uint64_t> key;
  key.reserve(32);
  append_bits(place_tcp.data(), 16, &key);
  append_bits(post_tcp.data(), 16, &key);
  auto it = memo.results.find(key);
  if (it == memo.results.end()) {
    Eigen::VectorXd found;
    const ReachStatus status = place_uncached(place_tcp, post_tcp, &found);
    it = memo.results.emplace(std::move(key), std::make_pair(status, std::move(found))).first;
  }
  if (q && it->second.first == ReachStatus::kOk) *q = it->second.second;
  return it->second.first;
}

ReachStatus ReachChecker::place_uncached(const Pose& place_tcp, const Pose& post_tcp,
                                         Eigen::VectorXd* q) {
  if (!hand_free(place_tcp, open_, false, true) || !hand_free(post_tcp, open_, false, true))
    return ReachStatus::kCollides;
  return solve(place_tcp, panda::kFingerMax, 2, 0, q);
}

}  // namespace shelfplan
