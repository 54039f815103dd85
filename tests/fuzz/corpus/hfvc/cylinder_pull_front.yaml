# INFEASIBLE: "push" a can towards the robot with a contact on its front: a contact can only
# push, and floor friction opposes the motion too.
description: pulling with a pushing contact
object: {catalogue: tomato_soup_can}
shelf: {type: full}
current: {position: [0.0, 0.0, 0.0505]}
subgoal: {position: [-0.05, 0.0, 0.0505]}
hand: {point: [-0.033, 0.0, 0.0], normal: [-1, 0, 0]}
friction: {environment: 0.4, hand: 0.6}
cone: {model: soc}
solver: ipopt
