# Pivot a tall box about its bottom back edge until it leans on the back wall (20 degrees):
# the two edge corners stick, the front corners separate. The hand pushes high on the front
# face. Subgoal: R_y(20 deg) about the edge line x = 0.128176, z = 0; the top back edge then
# touches the wall at x = 0.2.
description: cracker box tipped back about its bottom back edge against the back wall
object: {catalogue: cracker_box}              # 0.060 x 0.158 x 0.210 m, 0.411 kg
shelf: {type: full}
current: {position: [0.098176, 0.0, 0.105]}
subgoal: {position: [0.135897, 0.0, 0.108928], rpy_deg: [0, 20, 0]}
hand: {point: [-0.03, 0.0, 0.07], normal: [-1, 0, 0]}
friction: {environment: 0.5, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
