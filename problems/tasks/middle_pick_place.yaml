# A sugar box in the middle of a full shelf moved 15 cm to the right and turned by 30 degrees:
# graspable from above, so pick-and-place can do it in one step.
name: sugar-box-middle-to-right
shelf:
  type: no_top
object:
  catalogue: sugar_box
  scale: [1.0, 1.0, 0.8]
start:
  position: [0.0, 0.05]
  yaw_deg: 0
  stable_pose: z-
goal:
  position: [0.0, -0.15]
  yaw_deg: 30
  stable_pose: z-
robot:
  # 0.10 m higher than the default: the long fingers put a straight-down hand's reach at the
  # shelf's centre at TCP heights of ~0.15 m from the default base, too low to lift this box
  # over its own height (docs/sim.md, pick-and-place).
  base_position: [-0.60, 0.0, -0.30]
seed: 3
