# INFEASIBLE: drag a squat can with a top contact whose friction (0.2) is below the floor's (0.6).
description: top-contact drag of a can with too little hand friction
object: {catalogue: tuna_fish_can}
shelf: {type: full}
current: {position: [0.0, 0.0, 0.0165]}
subgoal: {position: [0.06, 0.0, 0.0165]}
hand: {point: [0.0, 0.0, 0.0165], normal: [0, 0, 1]}
friction: {environment: 0.6, hand: 0.2}
cone: {model: soc}
solver: ipopt
