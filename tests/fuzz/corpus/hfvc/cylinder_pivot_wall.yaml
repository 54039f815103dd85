# Pivot an upright can about the back point of its bottom rim until its top rim leans on the
# back wall (20 degrees). One rim point sticks, the other 15 separate. The hand is a small
# patch (4 points): a single point contact could not hold the can's roll about the line from
# the rim point to the hand.
description: tomato soup can tipped back against the back wall
object: {catalogue: tomato_soup_can}          # r 0.033, h 0.101 m, 0.349 kg
shelf: {type: full}
current: {position: [0.132456, 0.0, 0.0505]}
subgoal: {position: [0.151718, 0.0, 0.058741], rpy_deg: [0, 20, 0]}
hand:
  point: [-0.033, 0.0, 0.03]
  normal: [-1, 0, 0]
  patch: {radius: 0.008, points: 4}
friction: {environment: 0.5, hand: 0.8}
cone: {model: pyramid, sides: 8}
solver: ipopt
