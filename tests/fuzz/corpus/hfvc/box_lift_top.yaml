# INFEASIBLE: lift a box 3 cm with a contact on its top face. The floor contacts separate and a
# pressing hand cannot hold the object up against gravity.
description: lifting with a top contact
object: {catalogue: gelatin_box}              # 0.028 x 0.085 x 0.073 m, 0.097 kg
shelf: {type: full}
current: {position: [0.0, 0.0, 0.0365]}
subgoal: {position: [0.0, 0.0, 0.0665]}
hand: {point: [0.0, 0.0, 0.0365], normal: [0, 0, 1]}
friction: {environment: 0.5, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
