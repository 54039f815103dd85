// Random start scenes for gen-data (engine/data/scene_sampler.h).
#include "engine/data/scene_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "optim/hfvc/contacts.h"

namespace shelfplan {
namespace {

bool touches_a_wall(const SampledScene& s) {
  const std::vector<EnvironmentContact> c =
      find_environment_contacts(s.object.primitive, s.pose, s.pose, s.shelf.planes());
  return std::any_of(c.begin(), c.end(),
                     [](const EnvironmentContact& e) { return e.plane != "floor"; });
}

TEST(SceneSampler, ANearWallObjectTouchesTheWallAsAnHfvcContact) {
  // 2-10 mm gaps (the first training set's) put every wall beyond the synthesiser's 2 mm
  // contact tolerance: no slide along a wall could use it. Near-wall scenes now touch it.
  std::mt19937_64 rng(11);
  const SceneSamplerOptions o;
  int near = 0;
  for (int i = 0; i < 60; ++i) {
    const SampledScene s = sample_scene(o, rng);
    if (s.region == "middle") continue;
    ++near;
    const double d = distance_to_nearest_wall(s.shelf, s.object.primitive, s.pose);
    EXPECT_GE(d, 0.0) << i;
    EXPECT_LE(d, 0.0015 + 1e-9) << i << " " << s.region;
    EXPECT_TRUE(touches_a_wall(s)) << i << " " << s.region << " " << s.object.name;
    EXPECT_TRUE(s.near_wall);
  }
  EXPECT_GT(near, 20);
}

}  // namespace
}  // namespace shelfplan
