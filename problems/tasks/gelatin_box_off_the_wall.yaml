# The reference's kind of task (figure 14): a gelatin box pressed against the left wall must end
# up in the middle of the shelf, lying on its broad face. No grasp fits at the start, so it needs
# HFVC actions first. NOT solved today (docs/planning.md): near the wall the HFVC executions end
# in synthesis_failed (sideways slides of the tall thin box tip it) or no_approach.
# Schema: problems/README.md.
name: gelatin-box-off-the-wall
description: gelatin box against the left wall to the middle, lying on its broad face (needs HFVC first; not solved today)
tags: [wall->middle, different-stable-pose]
shelf:
  type: full                      # back, left, right and top walls; open front
  inner_size: [0.40, 0.60, 0.35]  # depth (x), width (y), height (z) of the free space, m
  wall_thickness: 0.02            # m
  friction: 0.6                   # object-shelf Coulomb coefficient (the one Bullet uses)
object:
  catalogue: gelatin_box          # YCB object (see problems/README.md for the list)
  scale: [1.0, 1.0, 1.0]          # per-axis scale of the catalogue primitive
start:
  position: [0.05, 0.285]         # x, y on the floor (m): 1 mm from the left wall
  yaw_deg: 90
  stable_pose: z-                 # which face rests on the floor
goal:
  position: [0.0, 0.0]
  yaw_deg: 0
  stable_pose: x-
planner:
  max_depth: 3
  max_expansions: 10
  budget_s: 30
  goal_position_tolerance: 0.015     # m
  goal_rotation_tolerance_deg: 10
solver: shelfplan-gi
seed: 1
