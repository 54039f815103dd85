#pragma once
// Precondition scorers: p(success | state, parameters), batched over the actions of one state,
// so what depends only on the state (the scene's encoding) is computed once. Registry by name
// (scorer_registry.cpp): a new scorer is one file with its factory plus one line in the table.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/planner/action.h"
#include "engine/planner/planning_state.h"
#include "engine/planner/probability_calibration.h"
#include "geometry/scene.h"
#include "sim/skill_options.h"

namespace shelfplan {

// What a scorer may need to be built. Not every scorer reads every field.
struct ScorerConfig {
  std::string model_path;              // learned: the model file
  ProbabilityCalibration calibration;  // learned: applied to the model's HFVC probabilities
  // est-primitive: the physical properties the robot is told (mass, frictions) and where it
  // stands; the shape comes from perception, never from here.
  ObjectSpec object;
  Shelf shelf;
  Pose robot_base = Pose::Identity();
  SkillOptions skill;
  uint64_t seed = 0;
};

struct ScoreResult {
  bool ok = true;
  std::string message;
  std::vector<double> p;  // one probability in [0, 1] per action, in order
};

class Scorer {
 public:
  virtual ~Scorer() = default;
  virtual std::string name() const = 0;
  // True for scorers that are too expensive for every parameter (they simulate): the planner
  // then prunes per subgoal first (uniformly, seeded) and scores only the survivors.
  virtual bool score_after_pruning() const { return false; }
  // Slow scorers stop at this wall-clock time and answer ok = false (the planner's budget).
  virtual void set_deadline(std::chrono::steady_clock::time_point) {}
  virtual ScoreResult score(const PlanningState& state, const std::vector<Action>& actions) = 0;
};

struct ScorerEntry {
  std::string name;
  std::string description;
  // Returns null and sets *error when the scorer cannot be built (e.g. no model file).
  std::unique_ptr<Scorer> (*make)(const ScorerConfig& config, std::string* error);
};

const std::vector<ScorerEntry>& scorer_registry();
// Null and *error set for an unknown name or a scorer that cannot be built.
std::unique_ptr<Scorer> make_scorer(const std::string& name, const ScorerConfig& config,
                                    std::string* error);
std::vector<std::string> scorer_names();

}  // namespace shelfplan
