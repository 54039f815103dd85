// data-stats: the figure-8 numbers on hand-made executions (ADD only over satisfied ones).
#include "engine/data/data_stats.h"

#include <gtest/gtest.h>

namespace shelfplan {
namespace {

const SegmentStats& segment(const DataStats& s, const std::string& panel, const std::string& name) {
  for (const auto& [p, segs] : s.panels)
    if (p == panel)
      for (const SegmentStats& g : segs)
        if (g.name == name) return g;
  throw std::runtime_error("no segment " + panel + "/" + name);
}

TEST(DataStats, SuccessRatioAndAddBySegment) {
  Dataset d;
  SceneRecord wall, middle;
  wall.object = "gelatin_box";
  wall.near_wall = true;
  middle.object = "tuna_fish_can";
  d.scenes = {wall, middle};
  auto add = [&](uint32_t scene, const std::string& type, bool label, double add_m) {
    ExecutionRecord e;
    e.scene = scene;
    e.type = type;
    e.skill = type == "pick_place" ? "pick_place" : "hfvc";
    e.status = label ? "completed" : "fault";
    if (!label) e.faults = {"joint_limit"};
    e.label = label;
    e.add_to_subgoal = add_m;
    d.executions.push_back(e);
  };
  add(0, "top_slide", true, 0.010);
  add(0, "top_slide", false, 0.300);  // a failure's ADD does not count
  add(0, "front_push", true, 0.030);
  add(1, "pick_place", false, 0.200);
  DataStatsBuilder b;
  b.add(d);
  const DataStats s = b.finish();
  EXPECT_EQ(s.executions, 4u);
  const SegmentStats& all = segment(s, "all", "all");
  EXPECT_DOUBLE_EQ(all.success_ratio, 0.5);
  EXPECT_NEAR(all.mean_add, 0.020, 1e-12);
  EXPECT_NEAR(all.median_add, 0.020, 1e-12);
  const SegmentStats& slide = segment(s, "parameter type", "top_slide");
  EXPECT_DOUBLE_EQ(slide.share, 0.5);
  EXPECT_DOUBLE_EQ(slide.success_ratio, 0.5);
  EXPECT_NEAR(slide.mean_add, 0.010, 1e-12);
  EXPECT_DOUBLE_EQ(segment(s, "position", "near wall").success_ratio, 2.0 / 3);
  EXPECT_DOUBLE_EQ(segment(s, "position", "middle").success_ratio, 0.0);
  EXPECT_EQ(segment(s, "object", "tuna_fish_can").executions, 1u);
  EXPECT_EQ(s.by_fault.at("joint_limit"), 2u);
  EXPECT_EQ(s.by_skill.at("pick_place"), 1u);
  const std::string table = data_stats_table(s);
  EXPECT_NE(table.find("top_slide"), std::string::npos);
  EXPECT_NE(table.find("50.0%"), std::string::npos);
}

}  // namespace
}  // namespace shelfplan
