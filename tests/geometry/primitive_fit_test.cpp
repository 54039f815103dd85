#include "geometry/primitive_fit.h"

#include <gtest/gtest.h>

#include "geometry/catalogue.h"
#include "geometry/perception.h"
#include "geometry/perception_eval.h"
#include "geometry/scene.h"

namespace shelfplan {
namespace {

double angle_between(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// The hand-written derivatives of the point residuals give the fits AutoDiff gives (same
// optimum, to far below the noise), on a box and on a cylinder, for both shape fits.
TEST(PrimitiveFit, AnalyticDerivativesGiveTheAutoDiffFits) {
  for (const char* object : {"sugar_box", "master_chef_can"}) {
    Shelf shelf;
    const Primitive p = find_catalogue_entry(object)->primitive;
    Placement pl;
    pl.position = {0.02, 0.04};
    pl.yaw = 0.3;
    pl.stable_pose = "z-";
    const Pose pose = placement_pose(p, pl);
    const Observation obs = observe_scene(shelf, p, pose, DepthNoise{}, 5);
    PerceptionOptions analytic, autodiff;
    autodiff.fit.analytic_derivatives = false;
    const PerceptionResult a = perceive(obs.cloud, analytic), b = perceive(obs.cloud, autodiff);
    ASSERT_EQ(a.status, PerceptionStatus::kOk) << object;
    ASSERT_EQ(b.status, PerceptionStatus::kOk) << object;
    for (const auto& [fa, fb] :
         {std::pair{a.cuboid, b.cuboid}, std::pair{a.cylinder, b.cylinder}}) {
      ASSERT_TRUE(fa.valid && fb.valid) << object;
      EXPECT_LT((fa.pose.translation() - fb.pose.translation()).norm(), 1e-5) << object;
      EXPECT_LT(angle_between(fa.pose, fb.pose), 1e-4) << object;
      EXPECT_LT((fa.primitive.size - fb.primitive.size).cwiseAbs().maxCoeff(), 1e-5) << object;
      EXPECT_NEAR(fa.trimmed_rms, fb.trimmed_rms, 1e-6) << object;
    }
    EXPECT_EQ(a.primitive.type, p.type) << object;
  }
}

}  // namespace
}  // namespace shelfplan
