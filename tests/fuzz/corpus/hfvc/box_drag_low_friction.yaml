# INFEASIBLE: drag a box with a top contact whose friction (0.1) is lower than the floor's
# (0.5). Pressing harder adds as much floor friction as hand friction, so no force works.
description: top-contact drag with too little hand friction
object:
  primitive: {type: cuboid, size: [0.12, 0.10, 0.04]}
  mass: 0.2
shelf: {type: full}
current: {position: [-0.10, 0.0, 0.02]}
subgoal: {position: [-0.04, 0.0, 0.02]}
hand: {point: [0.0, 0.0, 0.02], normal: [0, 0, 1]}
friction: {environment: 0.5, hand: 0.1}
cone: {model: pyramid, sides: 8}
solver: ipopt
