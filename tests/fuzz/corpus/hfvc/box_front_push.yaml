# Push a box from its open (front) side along the floor into the shelf. The hand normal is
# parallel to the motion, so there is no force direction: n_f = 0, pure velocity control.
description: potted meat can pushed 5 cm into the shelf by its front face
object: {catalogue: potted_meat_can}          # 0.050 x 0.097 x 0.082 m, 0.37 kg
shelf: {type: full}
current: {position: [-0.10, 0.0, 0.041], rpy_deg: [0, 0, 0]}
subgoal: {position: [-0.05, 0.0, 0.041], rpy_deg: [0, 0, 0]}
hand: {point: [-0.025, 0.0, 0.0], normal: [-1, 0, 0]}   # centre of the x- face
friction: {environment: 0.4, hand: 0.6}
cone: {model: pyramid, sides: 8}
solver: ipopt
