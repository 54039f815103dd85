// Which labels of older gen-data shards are still today's (engine/data/label_history.h).
#include "engine/data/label_history.h"

#include <gtest/gtest.h>

#include "engine/data/gen_data.h"

namespace shelfplan {
namespace {

TEST(LabelHistory, ReadsTheBehaviourOfAShardsGenerator) {
  EXPECT_EQ(shard_behaviour(R"({"behaviour":12,"seed":2028})"), 12);
  EXPECT_EQ(shard_behaviour(R"({"seed":2028})"), -1);
  EXPECT_EQ(shard_behaviour("not json"), -1);
  EXPECT_EQ(shard_behaviour(R"({"behaviour":"12"})"), -1);
}

// Behaviour 11 refused starts pressing above the cap (every HFVC label), 13 changed topples.
TEST(LabelHistory, TopplesBefore13AndEverythingBefore11AreStale) {
  EXPECT_FALSE(hfvc_label_current(9, "front_push"));
  EXPECT_FALSE(hfvc_label_current(10, "top_slide"));
  EXPECT_TRUE(hfvc_label_current(11, "top_slide"));
  EXPECT_TRUE(hfvc_label_current(12, "side_pivot"));
  EXPECT_FALSE(hfvc_label_current(12, "front_topple"));
  EXPECT_FALSE(hfvc_label_current(12, "top_topple"));
  EXPECT_FALSE(hfvc_label_current(12, "side_topple"));
  EXPECT_TRUE(hfvc_label_current(13, "side_topple"));
  EXPECT_TRUE(hfvc_label_current(13, "top_slide"));  // 14 changed pick-and-place only
  EXPECT_TRUE(hfvc_label_current(14, "top_topple"));
  EXPECT_TRUE(hfvc_label_current(kGenDataBehaviour, "front_topple"));
  EXPECT_FALSE(hfvc_label_current(kGenDataBehaviour + 1, "front_push"));  // a newer generator
  EXPECT_FALSE(hfvc_label_current(-1, "front_push"));                     // unknown
}

TEST(LabelHistory, PickAndPlaceRecordsAreNeverCurrentHfvcLabels) {
  DatasetInfo info;
  info.generator = R"({"behaviour":13})";
  ExecutionRecord ex;
  ex.skill = "pick_place";
  ex.type = "pick_place";
  EXPECT_FALSE(hfvc_label_current(info, ex));
  ex.skill = "hfvc";
  ex.type = "front_topple";
  EXPECT_TRUE(hfvc_label_current(info, ex));
  info.generator = R"({"behaviour":12})";
  EXPECT_FALSE(hfvc_label_current(info, ex));
}

}  // namespace
}  // namespace shelfplan
