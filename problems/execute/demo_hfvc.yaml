# Explicit HFVC skill parameters for `shelfplan execute` (docs/sim.md), for
# problems/tasks/gelatin_box_off_the_wall.yaml (gelatin box, yaw 90 deg: object +y points to world -x, the opening).
# Contact points and normals are in the object frame; subgoal_offset is applied to the task's
# start pose (translation in world axes).
hfvc:
  # Currently no_approach: IK finds no collision-free hand pose 3 cm in front of this face of
  # a box 1 mm from the wall (the collision checks reject every IK solution).
  - label: front-push                 # fingertips on the face towards the opening, push in
    contact: {point: [0.0, 0.0425, 0.0], normal: [0, 1, 0]}
    subgoal_offset: {position: [0.05, 0.0, 0.0]}
  # Press on the top face near its back end and drag the box 5 cm towards the opening, along
  # the wall. Pressing behind the centre keeps the box from tipping forwards: the floor's
  # friction (0.6) acts 7.3 cm below the hand, and the box is only 8.5 cm long.
  - label: top-slide-to-the-front
    contact: {point: [0.0, -0.03, 0.0365], normal: [0, 0, 1]}
    subgoal_offset: {position: [-0.05, 0.0, 0.0]}
  # Expected to fail (synthesis_failed): dragged across its 2.8 cm width, the 7.3 cm tall box
  # would tip over whatever the hand presses (friction 0.6 x height 7.3 cm > half width 1.4 cm),
  # and the force QP (optim/hfvc) finds no forces that balance it.
  - label: top-slide-off-the-wall
    contact: {point: [0.0, 0.0, 0.0365], normal: [0, 0, 1]}
    subgoal_offset: {position: [0.0, -0.05, 0.0]}
