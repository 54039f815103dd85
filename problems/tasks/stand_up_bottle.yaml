# A mustard bottle lying on its side in the middle must stand upright near the left front:
# a change of stable pose that pick-and-place makes by turning the hand a quarter turn while it
# carries the bottle. The straight hand line of that carry leaves the arm's reach half-way; the
# carry goes along a straight line in joint space instead (docs/sim.md, pick-and-place).
name: mustard-bottle-stand-up
tags: [middle->middle, different-stable-pose]
shelf:
  type: back
object:
  catalogue: mustard_bottle
  scale: [0.7060, 0.9740, 0.7838]
start:
  position: [-0.0275, -0.1405]
  yaw_deg: 0.00
  stable_pose: y-
goal:
  position: [-0.16, 0.13]
  yaw_deg: 0.00
  stable_pose: z-
seed: 76
