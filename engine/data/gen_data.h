#pragma once
// Data generation for the precondition model (appendix D.1-D.2 of the reference), one shard at
// a time: random scenes (engine/data/scene_sampler.h), rendered by the virtual cameras and
// perceived as `shelfplan perceive` does, skill parameters generated from the PERCEIVED
// primitive (engine/skills), a sample of them executed in Bullet from the same saved start
// state, each labelled (sim/outcome.h). Records go to the HFVC dataset format of
// optim/precondition/dataset.h, docs/data.md.
//
// Determinism: every scene draws from its own seed, scene_seed(run seed, global scene index),
// so a scene's records do not depend on the sharding, on --jobs or on what ran before, and a
// shard's file depends only on the options (write_dataset stores no timestamps).
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "engine/data/scene_sampler.h"
#include "optim/precondition/dataset.h"

namespace shelfplan {

struct GenDataOptions {
  uint64_t scenes = 0;  // over all shards
  uint64_t seed = 0;
  uint32_t per_scene = 20;  // executions sampled per scene (fewer when it has fewer parameters)
  uint32_t shard_count = 1;
  // Share of a scene's executions drawn from pick-and-place parameters (when it has any).
  double pick_place_fraction = 0.25;
  double depth_noise = 0.001;  // m, depth noise sigma of the virtual cameras
  // Points kept per scene: a seeded sample of the perceived object points and of the rest
  // (shelf and clutter), so a scene costs ~50 kB instead of the ~2 MB of the fused views.
  uint32_t object_points = 1024, environment_points = 3072;
  std::string hfvc_solver;  // "" = SkillOptions' default
  // HFVC subgoals like the planner's goal-directed ones (engine/planner/
  // skill_action_generator.cpp) added to each scene's grid: same stable pose, a horizontal
  // translation of 0.1-1.5 x the object's largest extent in a random direction, turned about
  // world z by up to 35 deg. The grid's steps are object-sized and turn by exactly 0 or 30 deg,
  // so without them the model never sees the short, arbitrary moves the planner asks it about
  // most (a goal one step away; measured on a held-out set of them, it answers them as well as
  // the grid's: docs/learning.md). 0 = none: the data are as without the option.
  uint32_t goal_steps = 0;
  // Draw the executions from those steps' HFVC parameters only (a held-out set that measures
  // the model on the planner's own questions).
  bool goal_steps_only = false;
  // How repeatable a label is (docs/data.md, "Label repeatability"): every sampled parameter is
  // executed `repeats` more times, each from the start with the true object moved by a random
  // planar offset and turn about world z (normal, these sigmas, redrawn until the placement is
  // valid: an object at a wall cannot be inside it) and with its own skill noise seed; the robot
  // aims at the same world contact point and subgoal, as it would with a perception error of that
  // size. Their labels are stored beside the first (ExecutionRecord::repeat_labels), which is
  // unchanged. 0 = none: the data are as without the option.
  uint32_t repeats = 0;
  double repeat_jitter_position = 0.0005;   // m, sigma per floor axis
  double repeat_jitter_rotation_deg = 0.5;  // deg, sigma of the turn
  SceneSamplerOptions sampler;
};

// Everything that determines the data, as one JSON object (shard index excluded): stored in
// every shard so merge-data can refuse shards of different runs.
std::string generator_json(const GenDataOptions& options);
// What a seed produces also depends on the code: bump this whenever parameter generation, the
// skills or the labels change, so that merge-data refuses to mix shards of two behaviours
// (resuming a run with a newer build). 2: HFVC parameters pass the skill's start synthesis.
// 3: pick-and-place grasps pass the skill's own entry, descent and lift planning.
// 4: the HFVC reach check tries 4 pre-contact poses per contact, roll-major (was 10).
// 5: the HFVC controller feeds the force QP's reaction forward, caps the hand force at 40 N, and
// the finger pads' torsional friction matches the synthesis' 5 mm patch (docs/sim.md).
// 6: the hand may also approach tilted into the shelf and down at once (sim/hfvc_approach.h).
// 7: the reach check gives up IK starts stuck away from the target (a few contacts of ~1 in 10
// scenes change: ReachOptions::abandon_stalled_ik_starts).
// 8: the straight entry into the shelf may start 3 cm before the opening when the arm cannot
// reach back to 10 cm on the goal's IK branch (SkillOptions::min_entry_clearance); placements
// keep the carried object's 5 mm off the walls and its lift below the top; an object standing
// closer to a wall than that is lifted along it (sim/pick_place_skill.cpp carry_check).
// 9: the shortened entry of 8 for pick-and-place grasps only (HFVC pre-contacts as in 7).
// 10: a pick-and-place grasp counts for a placement only if the skill plans its transfer,
// lowering and retreat there too (ReachOptions::exact_place_motion).
// 11: HFVC start commands whose press exceeds the hand's 40 N cap are refused, in the
// generator's start check and the skill (SkillOptions::refuse_start_press_above_cap).
// 12: cylinders also have grasps across the diameter tilted 30 and 45 deg from the axis
// (GraspOptions::cylinder_tilts), which changes the pick-and-place parameters of cylinders.
// 13: topples: the hand is followed with the object over half the turn only
// (SkillOptions::topple_follow_fraction 0.5) and the Cartesian controller is soft in rotation
// during topples (topple_rotation_stiffness 10 N m/rad), which changes the topple parameters
// and their labels.
// 14: a pick-and-place transfer that turns the hand by 60 deg or more may go along a straight
// joint-space line where the straight TCP line loses IK (PickPlaceOptions::joint_space_transfer),
// which adds a few placements in other stable poses. HFVC parameters and labels are unchanged.
inline constexpr int kGenDataBehaviour = 14;

struct ShardRange {
  uint32_t index = 0, count = 1;
  uint64_t begin = 0, end = 0;  // global scene indices [begin, end)
};
// Contiguous, as equal as possible: shard i gets scenes [i*N/K, (i+1)*N/K).
ShardRange shard_range(uint64_t scenes, uint32_t index, uint32_t count);
// "shard-00003-of-00016.h5"
std::string shard_file_name(uint32_t index, uint32_t count);
// SplitMix64 of the run seed and the scene index.
uint64_t scene_seed(uint64_t run_seed, uint64_t scene_index);

// Wall-clock cost of the stages of one scene.
struct SceneTiming {
  double render_s = 0, perceive_s = 0, parameters_s = 0, execute_s = 0;
  int executions = 0;
};

// The true start of one repeat (GenDataOptions::repeats): scene.pose moved by the repeat jitter,
// redrawn until the object is inside the shelf's free space; unmoved after 100 refusals.
Pose jittered_start(const SampledScene& scene, const GenDataOptions& options, std::mt19937_64& rng);

// One scene: its record and the executions tried from it (ExecutionRecord::scene = `row`).
// `executed` (may be empty) is called after each execution, for progress reports.
void generate_scene(const GenDataOptions& options, uint64_t scene_index, uint32_t row,
                    SceneRecord* scene, std::vector<ExecutionRecord>* executions,
                    SceneTiming* timing = nullptr, const std::function<void()>& executed = {});

struct ShardProgress {
  uint64_t scenes_done = 0, scenes_total = 0;
  uint64_t executions_done = 0;
  double fraction = 0;  // of the shard's work, counting executions within the current scene
};

struct ShardResult {
  DatasetStatus status;
  std::string path;
  uint64_t scenes = 0, executions = 0, positives = 0;
  SceneTiming timing;  // summed over the scenes
  double wall_s = 0, cpu_s = 0;
};

// Generates shard `index` of options.shard_count and writes it to dir/shard_file_name()
// atomically (complete or absent). `progress` is called after every execution and scene.
ShardResult run_shard(const GenDataOptions& options, uint32_t index, const std::string& dir,
                      const std::function<void(const ShardProgress&)>& progress = {});

}  // namespace shelfplan
