# The default task (`bash scripts/demo.sh`): a sugar box in the middle of the shelf must move
# 20 cm to the right and turn by 30 degrees. The planner finds the pick-and-place straight to the
# goal among ~220 parameters (HFVC subgoals x contacts, grasps x placements), executes it in the
# Bullet simulator, perceives again and stops when the goal test passes (1.5 cm, 10 deg).
# Why not the reference's wall task: see gelatin_box_off_the_wall.yaml. Schema: problems/README.md.
name: demo-sugar-box-to-the-right
description: sugar box from the middle 20 cm to the right, turned by 30 deg (one pick-and-place)
tags: [middle->middle, same-stable-pose]
shelf:
  type: no_top                    # back, left and right walls; open front and top
  inner_size: [0.40, 0.60, 0.35]  # depth (x), width (y), height (z) of the free space, m
object:
  catalogue: sugar_box            # YCB object (see problems/README.md for the list)
  scale: [1.0, 1.0, 0.8]          # per-axis scale of the catalogue primitive
start:
  position: [0.0, 0.05]           # x, y on the floor (m)
  yaw_deg: 0
  stable_pose: z-                 # which face rests on the floor
goal:
  position: [0.0, -0.15]
  yaw_deg: 30
  stable_pose: z-
robot:
  # 0.10 m higher than the default: the long fingers put a straight-down hand's reach at the
  # shelf's centre at TCP heights of ~0.15 m from the default base, too low to lift this box
  # over its own height (docs/sim.md, pick-and-place).
  base_position: [-0.60, 0.0, -0.30]
planner:
  max_depth: 3
  max_expansions: 10
  budget_s: 30
  goal_position_tolerance: 0.015     # m
  goal_rotation_tolerance_deg: 10
solver: shelfplan-gi                 # HFVC synthesis backend (~45 us per synthesis)
seed: 3
