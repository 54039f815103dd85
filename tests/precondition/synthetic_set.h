#pragma once
// A tiny synthetic training set for the unit tests (never for a shipped model): boxes of random
// size on a floor in front of a back wall, with parameters whose label follows a rule the model
// must learn from the parameter and the geometry (a push away from the wall succeeds, a push
// into it fails unless the box is far from the wall).
#include <random>

#include "optim/precondition/training_set.h"

namespace shelfplan::precondition::testing {

inline StateCloud synthetic_state(std::mt19937_64& rng, double wall_gap) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d half(0.03 + 0.01 * u(rng), 0.04 + 0.01 * u(rng), 0.05);
  StateCloud s;
  // Box centred at x = 0.2 - wall_gap - half.x (back wall at x = 0.2), on the floor z = 0.
  const Eigen::Vector3d centre(0.2 - wall_gap - half.x(), 0.05 * u(rng), half.z());
  s.object_pose = make_pose(centre);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d p(u(rng) * half.x(), u(rng) * half.y(), u(rng) * half.z());
    const int face = i % 3;
    p[face] = (i % 2 ? 1 : -1) * half[face];
    s.object_points.push_back((centre + p).cast<float>());
  }
  for (int i = 0; i < 300; ++i) {
    if (i % 3 == 0) {  // back wall
      s.environment_points.emplace_back(0.2f, float(0.3 * u(rng)), float(0.15 * (u(rng) + 1)));
      s.environment_segments.push_back(SegmentLabel::kBack);
    } else {
      s.environment_points.emplace_back(float(0.1 + 0.1 * u(rng)), float(0.3 * u(rng)), 0.0f);
      s.environment_segments.push_back(SegmentLabel::kFloor);
    }
  }
  return s;
}

inline TrainingSet synthetic_set(int scenes, int per_scene, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  TrainingSet set;
  for (int s = 0; s < scenes; ++s) {
    const double gap = s % 2 ? 0.005 : 0.1;
    TrainingScene scene;
    scene.state = synthetic_state(rng, gap);
    scene.scale = Eigen::Vector3d::Constant(0.6 + 0.7 * u(rng));
    scene.near_wall = gap < 0.05;
    scene.object = "synthetic_box";
    scene.source = "synthetic#" + std::to_string(s);
    set.scenes.push_back(scene);
    for (int k = 0; k < per_scene; ++k) {
      TrainingExample ex;
      ex.scene = static_cast<uint32_t>(s);
      const double dir = k % 2 ? 1.0 : -1.0;  // +x: into the wall
      const double dist = 0.03 + 0.04 * u(rng);
      ex.param.subgoal = scene.state.object_pose;
      ex.param.subgoal.translation().x() += dir * dist;
      ex.param.contact_point = Eigen::Vector3d(-dir * 0.03, 0.02 * (u(rng) - 0.5), 0.0);
      ex.param.contact_normal = Eigen::Vector3d(-dir, 0, 0);
      ex.label = dir < 0 || dist < gap;
      ex.reached = ex.param.subgoal;
      ex.reached.translation().x() -= dir * 0.01;  // falls 1 cm short
      ex.type = "front-push";
      set.examples.push_back(ex);
    }
  }
  return set;
}

inline ModelSizes tiny_sizes() {
  ModelSizes s;
  s.object_points = 32;
  s.environment_points = 32;
  s.centers = 8;
  s.neighbours = 4;
  s.point_width = 16;
  s.group_width = 16;
  s.center_width = 16;
  s.global_width = 16;
  s.head_width = 16;
  return s;
}

}  // namespace shelfplan::precondition::testing
