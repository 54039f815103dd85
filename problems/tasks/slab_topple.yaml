# A thin slab standing in the middle of a full shelf (a pudding box scaled to 2.3 x 8.8 x 7.9 cm,
# on its long side) must be laid on its face: only a topple changes its stable pose (the top
# slab leaves no grasp that turns it). Its two front topples (`params --skill hfvc`, types
# front_topple) lay it down only with SkillOptions::topple_follow_fraction 0.5 and 10 N m/rad of
# rotational stiffness, not with the defaults (docs/sim.md, topples).
name: slab-topple
shelf:
  type: full
object:
  catalogue: pudding_box
  scale: [0.6491, 0.8014, 0.8872]
start:
  position: [-0.04, 0.0]
  stable_pose: y+
goal:
  position: [0.02, 0.0]
  stable_pose: x-
solver: shelfplan-gi
seed: 7
