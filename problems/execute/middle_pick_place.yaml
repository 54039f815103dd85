# Explicit pick-and-place skill parameters for `shelfplan execute` (docs/sim.md), for
# problems/tasks/middle_pick_place.yaml (sugar box 38 x 89 x 140 mm standing upright at
# (0, 0.05), yaw 0: object axes = world axes). A parameter is a grasp (object frame, sim/grasp.h)
# and a placement (a floor pose, written like a task's goal).
pick_place:
  - label: from-above-to-the-goal     # pads on the two x faces (38 mm), hand straight down
    grasp: {approach: [0, 0, -1], closing: [1, 0, 0], depth: 0.03}
    placement: {position: [0.0, -0.15], yaw_deg: 30, stable_pose: z-}
  - label: any-grasp-to-the-goal      # no grasp given: the first ranked grasp that plans
    placement: {position: [0.0, -0.15], yaw_deg: 30, stable_pose: z-}
  - label: from-above-to-the-front-left   # shallower grasp, turned the other way
    grasp: {approach: [0, 0, -1], closing: [1, 0, 0], depth: 0.03}
    placement: {position: [-0.08, 0.15], yaw_deg: -20, stable_pose: z-}
  - label: from-above-to-the-back         # no_approach: the arm is stretched out near x = 0.08
    grasp: {approach: [0, 0, -1], closing: [1, 0, 0], depth: 0.05}
    placement: {position: [0.08, 0.05], yaw_deg: -20, stable_pose: z-}
