#include "sim/hfvc_approach.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "sim/hfvc_skill.h"
#include "sim/ik.h"
#include "sim/panda.h"

namespace shelfplan {
namespace {

struct Candidate {
  Eigen::Vector3d axis;  // world, TCP z
  double tilt = 0, roll = 0;
};

// The hand axes of hfvc_hand_axes, four rolls each.
std::vector<Candidate> candidate_axes(const Eigen::Vector3d& n, double max_tilt) {
  std::vector<Candidate> out;
  for (const HandAxis& h : hfvc_hand_axes(n, max_tilt))
    for (int roll = 0; roll < 4; ++roll) out.push_back({h.axis, h.tilt, roll * M_PI / 2});
  return out;
}

// The object pose a fraction s of the way from T0 to T1 (centroid straight, rotation slerped).
Pose interpolate(const Pose& T0, const Pose& T1, double s) {
  const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
  return make_pose(T0.translation() + s * (T1.translation() - T0.translation()),
                   r0.slerp(s, r1).toRotationMatrix());
}

// How far along the motion from T0 to T1 the hand follows the object: all the way within a
// stable pose, SkillOptions::topple_follow_fraction for a topple.
double follow_fraction(const Pose& T0, const Pose& T1, const SkillOptions& o) {
  return hfvc_is_topple(T0, T1) ? o.topple_follow_fraction : 1.0;
}

// The pose a fraction f of the way from T0 to T1; exactly T1 for f = 1.
Pose followed_pose(const Pose& T0, const Pose& T1, double f) {
  return f < 1.0 ? interpolate(T0, T1, f) : T1;
}

}  // namespace

std::vector<HandAxis> hfvc_hand_axes(const Eigen::Vector3d& n, double max_tilt) {
  const Eigen::Vector3d a = -n.normalized();
  std::vector<HandAxis> dirs{{a, 0.0}};
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // Into the shelf and down at once: a side push next to a wall needs both (the single tilts
  // put the palm on the floor or the arm on the wall; bench-labels' box-side-push, docs/sim.md).
  // Sideways tilts only after all the others: they put the arm across the shelf, which a
  // pose in the open middle does not need.
  for (const std::vector<Eigen::Vector3d>& group :
       {std::vector<Eigen::Vector3d>{-z, x}, std::vector<Eigen::Vector3d>{(x - z).normalized()},
        std::vector<Eigen::Vector3d>{y, -y}}) {
    for (const double deg : {20.0, 40.0, 60.0}) {
      const double t = deg * M_PI / 180;  // exact: 60° must pass a 60° max_tilt
      if (t > max_tilt + 1e-9) break;
      for (const Eigen::Vector3d& u : group) {
        Eigen::Vector3d w = u - u.dot(a) * a;
        if (w.norm() < 1e-6) continue;
        w.normalize();
        dirs.push_back({std::cos(t) * a + std::sin(t) * w, t});
      }
    }
  }
  std::vector<HandAxis> out;
  for (const HandAxis& h : dirs)
    if (h.axis.z() <= 0.5 && h.axis.x() >= -0.5) out.push_back(h);
  return out;
}

Eigen::Vector3d fingertip_touch_point(const Eigen::Vector3d& n, double opening) {
  // Outer corners of the two fingertips (the inner ones never go deeper along a direction).
  const double hx = 0.5 * panda::kFingerWidth, hy = opening + panda::kFingerThickness;
  const std::vector<Eigen::Vector3d> corners{
      {hx, hy, 0}, {-hx, hy, 0}, {hx, -hy, 0}, {-hx, -hy, 0}};
  double best = 1e9;
  for (const Eigen::Vector3d& c : corners) best = std::min(best, n.dot(c));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int k = 0;
  for (const Eigen::Vector3d& c : corners)
    if (n.dot(c) < best + 1e-4) {
      sum += c;
      ++k;
    }
  return sum / k;
}

HfvcApproachPlanner::HfvcApproachPlanner(const PlanningScene& scene, const SkillOptions& options)
    : scene_(scene),
      options_(options),
      checker_(std::make_unique<CollisionChecker>(*scene.model, scene.robot_base, scene.shelf,
                                                  scene.object, scene.object_pose)) {}

HfvcApproachPlanner::~HfvcApproachPlanner() = default;

// One candidate hand pose for a contact: the TCP placed so that the fingertips' touching point
// lands on the contact point, and the pre-contact pose further out along the normal.
struct HfvcApproachPlanner::CandidatePose {
  Candidate axis;
  Eigen::Vector3d touch = Eigen::Vector3d::Zero();  // TCP frame
  Pose contact = Pose::Identity(), pre = Pose::Identity();
};

double HfvcApproachPlanner::fingers() const {
  return scene_.q.size() > panda::kFingerDof0 ? scene_.q[panda::kFingerDof0] : 0.0;
}

std::vector<HfvcApproachPlanner::CandidatePose> HfvcApproachPlanner::candidate_poses(
    const Eigen::Vector3d& contact_point, const Eigen::Vector3d& contact_normal) const {
  const Pose& T_O = scene_.object_pose;
  const Eigen::Vector3d c_w = T_O * contact_point;
  const Eigen::Vector3d n_w = (T_O.linear() * contact_normal).normalized();
  std::vector<CandidatePose> out;
  for (const Candidate& cd : candidate_axes(n_w, options_.max_approach_tilt)) {
    CandidatePose c;
    c.axis = cd;
    const Eigen::Matrix3d R = frame_from_z(cd.axis, cd.roll);
    c.touch = fingertip_touch_point(R.transpose() * n_w, fingers());
    c.contact = make_pose(c_w - R * c.touch, R);
    c.pre = make_pose(c.contact.translation() + options_.precontact_offset * n_w, R);
    out.push_back(c);
  }
  return out;
}

// Stage 1: the gripper at the pre-contact pose (shelf and object, with the margin) and at the
// contact, where the fingertips are at the contact (a low front contact is 1 cm above the
// floor, a top contact next to a wall): they must not penetrate, the palm keeps the margin.
HfvcApproachPlanner::GripperReport HfvcApproachPlanner::check_at_contact(
    const CandidatePose& c) const {
  const double m = options_.collision_margin;
  GripperReport r{checker_->check_gripper(c.pre, fingers(), m, true),
                  "hand at the pre-contact pose"};
  if (r.collision.collides) return r;
  return {checker_->check_gripper(c.contact, fingers(), m, false, 0.0), "hand at the contact"};
}

// Stage 2: carried rigidly with the object to the subgoal (the hand contact sticks).
HfvcApproachPlanner::GripperReport HfvcApproachPlanner::check_carried(const CandidatePose& c,
                                                                      const Pose& subgoal) const {
  const Pose& T_O = scene_.object_pose;
  GripperReport r{{}, "hand carried to the subgoal"};
  const double f = follow_fraction(T_O, subgoal, options_);
  for (int k = 1; k <= options_.follow_samples && !r.collision.collides; ++k) {
    const double s = f * k / options_.follow_samples;
    const Pose T = interpolate(T_O, subgoal, s) * T_O.inverse() * c.contact;
    r.collision = checker_->check_gripper(T, fingers(), options_.follow_margin, false, 0.0);
  }
  return r;
}

std::vector<int> HfvcApproachPlanner::gripper_clear_at_contact(
    const Eigen::Vector3d& contact_point, const Eigen::Vector3d& contact_normal,
    int max_count) const {
  const std::vector<CandidatePose> cands = candidate_poses(contact_point, contact_normal);
  std::vector<int> out;
  for (size_t i = 0; i < cands.size() && static_cast<int>(out.size()) < max_count; ++i)
    if (!check_at_contact(cands[i]).collision.collides) out.push_back(static_cast<int>(i));
  return out;
}

bool HfvcApproachPlanner::gripper_clear_when_carried(const Eigen::Vector3d& contact_point,
                                                     const Eigen::Vector3d& contact_normal,
                                                     const std::vector<int>& candidates,
                                                     const Pose& subgoal) const {
  const std::vector<CandidatePose> cands = candidate_poses(contact_point, contact_normal);
  for (const int k : candidates)
    if (k >= 0 && k < static_cast<int>(cands.size()) &&
        !check_carried(cands[static_cast<size_t>(k)], subgoal).collision.collides)
      return true;
  return false;
}

HfvcApproach HfvcApproachPlanner::plan(const HfvcParameter& p) const {
  const SkillOptions& o = options_;
  const CollisionChecker& checker = *checker_;
  const Pose& T_O = scene_.object_pose;
  const double fingers = this->fingers();
  // The object's (and the hand's) world motion while the hand follows it.
  const double f = follow_fraction(T_O, p.subgoal, o);
  const Pose carry = followed_pose(T_O, p.subgoal, f) * T_O.inverse();
  const double m = o.collision_margin;

  HfvcApproach best;
  const std::vector<CandidatePose> cands = candidate_poses(p.contact_point, p.contact_normal);
  best.candidates = static_cast<int>(cands.size());
  std::string last = "no candidate hand axis";
  for (size_t i = 0; i < cands.size(); ++i) {
    const Candidate& cd = cands[i].axis;
    const Pose& contact = cands[i].contact;
    const Pose& pre = cands[i].pre;
    const Eigen::Vector3d& touch = cands[i].touch;
    // 1-2: the gripper alone, no IK.
    GripperReport r = check_at_contact(cands[i]);
    if (!r.collision.collides) r = check_carried(cands[i], p.subgoal);
    char what[64];
    std::snprintf(what, sizeof what, "tilt %.0f roll %.0f: ", cd.tilt * 180 / M_PI,
                  cd.roll * 180 / M_PI);
    if (r.collision.collides) {
      last = std::string(r.stage) + ": " + r.collision.robot_link + " hits " + r.collision.other;
      best.rejections.push_back(what + last);
      continue;
    }
    ++best.candidates_ik;
    // 3: the arm, for the whole motion, from the IK branch of the pre-contact pose.
    const Pose goal_tcp = carry * contact;
    Eigen::VectorXd q_end;
    std::string follow_why;
    // The arm and palm clear of the shelf (the fingers were checked above, on the hand poses).
    const ConfigurationFilter shelf_free = [&](const Eigen::VectorXd& q) {
      return !checker.check(q, m, false, false).collides;
    };
    const ConfigurationFilter whole_motion = [&](const Eigen::VectorXd& q_pre) {
      std::vector<Eigen::VectorXd> in, along;
      if (!ik_line(scene_, o.ik, o.max_joint_jump, q_pre, pre, contact, shelf_free, &in,
                   &follow_why))
        return false;
      // Sample the carried motion at the interpolated object poses (a line in TCP space would
      // not follow a rotation about the object's centroid).
      Eigen::VectorXd q = in.back();
      const int n = std::max(1, static_cast<int>(std::ceil(std::max(
                                    (goal_tcp.translation() - contact.translation()).norm() / 0.01,
                                    rotation_angle(carry.linear()) / 0.05))));
      for (int k = 1; k <= n; ++k) {
        const Pose Tk = interpolate(T_O, p.subgoal, f * k / n) * T_O.inverse() * contact;
        std::vector<Eigen::VectorXd> seg;
        const Pose Tprev = interpolate(T_O, p.subgoal, f * (k - 1) / n) * T_O.inverse() * contact;
        if (!ik_line(scene_, o.ik, o.max_joint_jump, q, Tprev, Tk, shelf_free, &seg, &follow_why))
          return false;
        q = seg.back();
      }
      q_end = q;
      return true;
    };
    std::string why;
    const auto plan = plan_tcp_approach(scene_, checker, {pre}, true, fingers, o, o.entry_clearance,
                                        &why, whole_motion);
    if (!plan) {
      last = why + (follow_why.empty() ? "" : " (motion to the subgoal: " + follow_why + ")");
      best.rejections.push_back(what + last);
      continue;
    }
    best.feasible = true;
    best.plan = *plan;
    best.precontact_tcp = pre;
    best.contact_tcp = contact;
    best.subgoal_tcp = goal_tcp;
    best.touch_point_tcp = touch;
    best.q_precontact = plan->line.back();
    best.q_subgoal = q_end;
    best.tilt = cd.tilt;
    best.roll = cd.roll;
    best.candidate = static_cast<int>(i);
    char buf[96];
    std::snprintf(buf, sizeof buf, "candidate %zu of %zu: tilt %.0f deg, roll %.0f deg", i,
                  cands.size(), cd.tilt * 180 / M_PI, cd.roll * 180 / M_PI);
    best.message = buf;
    return best;
  }
  best.message = last;
  return best;
}

bool hfvc_is_topple(const Pose& start, const Pose& subgoal) {
  const Eigen::Vector3d up0 = start.linear().transpose().col(2);
  const Eigen::Vector3d up1 = subgoal.linear().transpose().col(2);
  return up0.dot(up1) < std::cos(M_PI / 4);
}

Pose hfvc_followed_pose(const Pose& start, const Pose& subgoal, const SkillOptions& options) {
  return followed_pose(start, subgoal, follow_fraction(start, subgoal, options));
}

HfvcApproach plan_hfvc_approach(const PlanningScene& scene, const HfvcParameter& parameter,
                                const SkillOptions& options) {
  return HfvcApproachPlanner(scene, options).plan(parameter);
}

}  // namespace shelfplan
