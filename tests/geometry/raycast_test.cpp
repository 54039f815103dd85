#include "geometry/raycast_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include "geometry/contact_grid.h"
#include "geometry/depth_camera.h"
#include "geometry/image_io.h"

namespace shelfplan {
namespace {

TEST(Raycast, RayHitsABoxWhereGeometrySays) {
  RaycastScene scene;
  scene.add_box(make_pose({1, 0, 0}), {0.2, 0.4, 0.6}, SegmentLabel::kObject);
  scene.commit();
  const RayHit h = scene.cast({0, 0.05, 0.1}, {1, 0, 0});
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 0.9, 1e-6);
  EXPECT_NEAR(h.point.x(), 0.9, 1e-6);
  EXPECT_LT((h.normal - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-6);
  EXPECT_EQ(h.label, SegmentLabel::kObject);
  EXPECT_FALSE(scene.cast({0, 0.5, 0}, {1, 0, 0}).hit);        // passes beside it
  EXPECT_FALSE(scene.cast({0, 0, 0}, {1, 0, 0}, 0, 0.5).hit);  // t_max short of it
}

TEST(Raycast, RandomRaysHitACylinderOnItsSurface) {
  const Primitive can = Primitive::cylinder(0.05, 0.12);
  Pose pose = make_pose({0.3, -0.1, 0.2});
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  RaycastScene scene;
  scene.add_shape(primitive_shape(can, pose), SegmentLabel::kObject);
  scene.commit();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  int hits = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d origin =
        pose.translation() + 0.5 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d target =
        pose * Eigen::Vector3d(0.04 * n(rng), 0.04 * n(rng), 0.05 * n(rng));
    const RayHit h = scene.cast(origin, target - origin);
    if (!h.hit) continue;
    ++hits;
    // On the surface up to the facet chord error R(1 - cos(pi/128)) ~ 15 um plus float rounding.
    EXPECT_LT(std::abs(surface_signed_distance(can, pose.inverse() * h.point)), 5e-5);
  }
  EXPECT_GT(hits, 250);  // targets are sampled around the centre, some miss
}

TEST(Raycast, CapsuleAndLabels) {
  RaycastScene scene;
  scene.add_capsule(make_pose({0, 0, 0}), 0.05, 0.2, SegmentLabel::kRobot);
  scene.add_box(make_pose({0, 0, -1}), {1, 1, 0.1}, SegmentLabel::kFloor);
  scene.commit();
  RayHit h = scene.cast({0, 0, 1}, {0, 0, -1});  // down onto the top hemisphere
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.point.z(), 0.15, 2e-3);
  EXPECT_EQ(h.label, SegmentLabel::kRobot);
  h = scene.cast({0.3, 0, 1}, {0, 0, -1});  // beside it, onto the floor slab
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.point.z(), -0.95, 1e-6);
  EXPECT_EQ(h.label, SegmentLabel::kFloor);
}

TEST(DepthCamera, NoiselessDepthDeprojectsOntoTheScene) {
  const Shelf shelf;
  const Primitive box = Primitive::cuboid(0.06, 0.15, 0.2);
  const Pose pose = make_pose({0.05, 0.02, 0.1});
  const RaycastScene scene = make_shelf_scene(shelf, &box, &pose);
  std::mt19937_64 rng(1);
  std::vector<DepthImage> images;
  for (const Camera& c : default_cameras(shelf))
    images.push_back(render_depth(scene, c, DepthNoise::none(), rng));
  ASSERT_EQ(images.size(), 3u);
  const LabelledCloud cloud = fuse_depth_images(images);
  ASSERT_GT(cloud.size(), 100000u);
  std::map<SegmentLabel, int> count;
  for (size_t i = 0; i < cloud.size(); ++i) {
    ++count[cloud.truth[i]];
    if (cloud.truth[i] == SegmentLabel::kObject) {
      EXPECT_LT(std::abs(surface_signed_distance(box, pose.inverse() * cloud.points[i])), 1e-4);
    } else if (cloud.truth[i] == SegmentLabel::kFloor &&
               cloud.points[i].x() > -shelf.depth() / 2 + 1e-3) {
      EXPECT_NEAR(cloud.points[i].z(), 0.0, 1e-4);  // the floor's top surface
    }
  }
  // The cameras together see the object, the floor and every wall of a full shelf.
  for (SegmentLabel l : {SegmentLabel::kObject, SegmentLabel::kFloor, SegmentLabel::kBack,
                         SegmentLabel::kLeft, SegmentLabel::kRight, SegmentLabel::kTop})
    EXPECT_GT(count[l], 1000) << to_string(l);
}

TEST(DepthCamera, NoiseHasTheRequestedSpreadAndGrazingDropout) {
  RaycastScene scene;
  scene.add_box(make_pose({0, 0, -0.05}), {4, 4, 0.1},
                SegmentLabel::kFloor);  // top surface at z = 0
  scene.commit();
  // Looking straight down from 1 m: every depth is 1 m, so the spread is the noise.
  Camera cam = look_at("down", {0, 0, 1}, {0, 0.001, 0});
  DepthNoise noise;
  noise.sigma = 0.002;
  std::mt19937_64 rng(5);
  const DepthImage img = render_depth(scene, cam, noise, rng);
  double sum = 0, sq = 0;
  int n = 0;
  for (int v = 100; v < 140; ++v)
    for (int u = 140; u < 180; ++u) {
      const double z = img.at(u, v);
      ASSERT_GT(z, 0);
      // Depth along the optical axis of a flat floor 1 m below is 1 m for every pixel.
      sum += z - 1.0;
      sq += (z - 1.0) * (z - 1.0);
      ++n;
    }
  EXPECT_NEAR(sum / n, 0.0, 3e-4);
  EXPECT_NEAR(std::sqrt(sq / n), 0.002, 2e-4);
  // A camera skimming the floor at 88+ degrees incidence gets no returns far away.
  Camera skim = look_at("skim", {0, 0, 0.02}, {3, 0, 0.0});
  const DepthImage far = render_depth(scene, skim, DepthNoise{}, rng);
  int returns_far = 0;
  for (int u = 0; u < far.width(); ++u) returns_far += far.at(u, far.height() / 2 + 2) > 1.5f;
  EXPECT_EQ(returns_far, 0);
}

TEST(ImageIo, WritesPngAndPly) {
  const Shelf shelf;
  const RaycastScene scene = make_shelf_scene(shelf, nullptr, nullptr);
  std::mt19937_64 rng(1);
  const DepthImage img = render_depth(scene, default_cameras(shelf)[0], DepthNoise{}, rng);
  const std::string dir = ::testing::TempDir();
  EXPECT_TRUE(write_depth_png(dir + "/d.png", img).ok);
  EXPECT_TRUE(write_depth_png(dir + "/d16.png", img, DepthPngMode::kMillimetres).ok);
  EXPECT_TRUE(write_label_png(dir + "/l.png", img.width(), img.height(), img.label).ok);
  const LabelledCloud cloud = fuse_depth_images({img}, 4);
  EXPECT_TRUE(write_ply(dir + "/c.ply", cloud.points, cloud.truth).ok);
  FILE* f = std::fopen((dir + "/d.png").c_str(), "rb");
  ASSERT_NE(f, nullptr);
  unsigned char sig[8];
  ASSERT_EQ(std::fread(sig, 1, 8, f), 8u);
  std::fclose(f);
  EXPECT_EQ(sig[1], 'P');
  EXPECT_EQ(sig[2], 'N');
  EXPECT_FALSE(write_depth_png("/nonexistent-dir/x.png", img).ok);
}

}  // namespace
}  // namespace shelfplan
