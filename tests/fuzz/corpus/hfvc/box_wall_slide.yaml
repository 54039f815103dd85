# Slide a box along the left wall: the hand presses it against the wall from its right face
# (force direction into the wall, +y) while moving it into the shelf; floor and wall contacts
# slide.
description: box pressed against the left wall and slid 8 cm along it
object:
  primitive: {type: cuboid, size: [0.08, 0.06, 0.05]}
  mass: 0.25
shelf: {type: full}
current: {position: [-0.10, 0.27, 0.025]}
subgoal: {position: [-0.02, 0.27, 0.025]}
hand: {point: [0.0, -0.03, 0.0], normal: [0, -1, 0]}
friction: {environment: 0.3, hand: 0.8}
cone: {model: pyramid, sides: 4}
solver: ipopt
