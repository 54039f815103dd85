# Slide a squat can sideways with a top contact (second-order friction cones).
description: tuna can dragged 6 cm to the left by a top contact
object: {catalogue: tuna_fish_can}            # r 0.0425, h 0.033 m, 0.171 kg
shelf: {type: full}
current: {position: [0.0, 0.0, 0.0165]}
subgoal: {position: [0.0, 0.06, 0.0165]}
hand: {point: [0.0, 0.0, 0.0165], normal: [0, 0, 1]}
friction: {environment: 0.3, hand: 0.8}
cone: {model: soc}
solver: ipopt
