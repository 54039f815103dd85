# Push an upright can from the front along the floor: 16 rim points slide, n_f = 0.
description: tomato soup can pushed 5 cm into the shelf
object: {catalogue: tomato_soup_can}          # r 0.033, h 0.101 m, 0.349 kg
shelf: {type: full}
current: {position: [-0.10, 0.10, 0.0505]}
subgoal: {position: [-0.05, 0.10, 0.0505]}
hand: {point: [-0.033, 0.0, 0.0], normal: [-1, 0, 0]}
friction: {environment: 0.4, hand: 0.6}
cone: {model: soc}
solver: ipopt
