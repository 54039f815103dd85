#include "optim/precondition/training_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace shelfplan::precondition {

size_t TrainingSet::positives() const {
  return static_cast<size_t>(std::count_if(examples.begin(), examples.end(),
                                           [](const TrainingExample& e) { return e.label; }));
}

void cap_examples_per_scene(TrainingSet* set, int k, uint64_t seed) {
  if (k <= 0) return;
  std::vector<std::vector<size_t>> by_scene(set->scenes.size());
  for (size_t i = 0; i < set->examples.size(); ++i) by_scene[set->examples[i].scene].push_back(i);
  std::vector<bool> keep(set->examples.size(), false);
  std::mt19937_64 rng(seed);
  for (std::vector<size_t>& idx : by_scene) {
    std::shuffle(idx.begin(), idx.end(), rng);
    for (size_t j = 0; j < idx.size() && j < static_cast<size_t>(k); ++j) keep[idx[j]] = true;
  }
  std::vector<TrainingExample> kept;
  for (size_t i = 0; i < set->examples.size(); ++i)
    if (keep[i]) kept.push_back(std::move(set->examples[i]));
  set->examples = std::move(kept);
}

namespace {

// How close the scale is to an end of [0.6, 1.3] on its most extreme axis.
double extremeness(const Eigen::Vector3d& scale) {
  double d = INFINITY;
  for (int a = 0; a < 3; ++a) d = std::min({d, std::abs(scale[a] - 0.6), std::abs(scale[a] - 1.3)});
  return d;
}

}  // namespace

void split_by_scale(const TrainingSet& all, double fraction, TrainingSet* train,
                    TrainingSet* held_out) {
  std::vector<size_t> count(all.scenes.size(), 0);
  for (const TrainingExample& e : all.examples) ++count[e.scene];
  std::vector<size_t> order(all.scenes.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return extremeness(all.scenes[a].scale) < extremeness(all.scenes[b].scale);
  });
  const double want = fraction * static_cast<double>(all.examples.size());
  std::vector<bool> out(all.scenes.size(), false);
  double taken = 0;
  for (size_t s : order) {
    if (taken >= want) break;
    if (count[s] == 0) continue;
    out[s] = true;
    taken += static_cast<double>(count[s]);
  }
  *train = {};
  *held_out = {};
  std::vector<int64_t> remap(all.scenes.size(), -1);
  for (size_t s = 0; s < all.scenes.size(); ++s) {
    TrainingSet* to = out[s] ? held_out : train;
    remap[s] = static_cast<int64_t>(to->scenes.size());
    to->scenes.push_back(all.scenes[s]);
  }
  for (const TrainingExample& e : all.examples) {
    TrainingExample copy = e;
    copy.scene = static_cast<uint32_t>(remap[e.scene]);
    (out[e.scene] ? held_out : train)->examples.push_back(std::move(copy));
  }
}

}  // namespace shelfplan::precondition
