# Slide a can along the back wall by pushing its side: the wall guides it, floor and wall
# contacts slide. (Pressing it against the wall from the front instead cannot work: wall,
# floor and hand friction would all spin the can, and the quasi-static balance has no answer.)
description: master chef can pushed 8 cm to the right along the back wall
object: {catalogue: master_chef_can}          # r 0.051, h 0.139 m, 0.414 kg
shelf: {type: full}
current: {position: [0.149, 0.0, 0.0695]}
subgoal: {position: [0.149, -0.08, 0.0695]}
hand: {point: [0.0, 0.051, 0.0], normal: [0, 1, 0]}
friction: {environment: 0.3, hand: 0.8}
cone: {model: soc}
solver: ipopt
