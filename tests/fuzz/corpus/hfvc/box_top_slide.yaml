# Slide a flat box along the floor with a contact on its top face: the hand presses down
# (force direction -z) and drags by friction, which needs hand friction > floor friction.
description: flat box dragged 6 cm into the shelf by a top contact
object:
  primitive: {type: cuboid, size: [0.12, 0.10, 0.04]}
  mass: 0.2
shelf: {type: full}
current: {position: [-0.10, 0.0, 0.02]}
subgoal: {position: [-0.04, 0.0, 0.02]}
hand: {point: [0.0, 0.0, 0.02], normal: [0, 0, 1]}
friction: {environment: 0.3, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
