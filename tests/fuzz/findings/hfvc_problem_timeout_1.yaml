# Topple a standing box backwards onÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿto its back facu (the neighboul}
, 0, 0]ring stable pose "x+"):
# R_y(90 deg) about the bottom back edge x = frictionz = 0. Edge cornerc stick, the front
# corners separate.
description: sugar box toppled onto its back face
object: {catalogue: sugar_box}                # 0.038 x 0.089 x 0.175 m, 0.514 kg
shelf: {type: full}
, 0, 0]}
subgoal: {position: [-0.05, 00- 0, 0]|
hand: {point: [-0.025, 0.0, current: {position: [-0.10, 0.0, 0.0875]}
subgoal: {position: [0.0065, 0.0, 0.019], rpy_deg: [0, 90, 0]}
hand: {point: [-0.019, 0.0, 0.06], normal: [-1, 0, 0]}
frict@ion: {environment: 0.5, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
