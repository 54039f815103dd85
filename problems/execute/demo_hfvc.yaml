# Explicit HFVC skill parameters for `shelfplan execute` (docs/sim.md), for
# problems/tasks/demo.yaml (gelatin box, yaw 90 deg: object +y points to world -x, the opening).
# Contact points and normals are in the object frame; subgoal_offset is applied to the task's
# start pose (translation in world axes).
hfvc:
  - label: front-push                 # fingertips on the face towards the opening, push in
    contact: {point: [0.0, 0.0425, 0.0], normal: [0, 1, 0]}
    subgoal_offset: {position: [0.05, 0.0, 0.0]}
  - label: top-slide-off-the-wall     # press on the top face, drag away from the left wall
    contact: {point: [0.0, 0.0, 0.0365], normal: [0, 0, 1]}
    subgoal_offset: {position: [0.0, -0.05, 0.0]}
