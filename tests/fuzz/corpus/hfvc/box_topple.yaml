# Topple a standing box backwards onto its back face (the neighbouring stable pose "x+"):
# R_y(90 deg) about the bottom back edge x = -0.081, z = 0. Edge corners stick, the front
# corners separate.
description: sugar box toppled onto its back face
object: {catalogue: sugar_box}                # 0.038 x 0.089 x 0.175 m, 0.514 kg
shelf: {type: full}
current: {position: [-0.10, 0.0, 0.0875]}
subgoal: {position: [0.0065, 0.0, 0.019], rpy_deg: [0, 90, 0]}
hand: {point: [-0.019, 0.0, 0.06], normal: [-1, 0, 0]}
friction: {environment: 0.5, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
