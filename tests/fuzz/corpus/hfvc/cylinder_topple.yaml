# Topple an upright can onto its side (stable pose "side"): R_y(90 deg) about the line tangent
# to the bottom rim at its back point x = -0.067, z = 0. That rim point sticks, the rest
# separate. Patch contact, as for the pivot.
description: tomato soup can toppled onto its side
object: {catalogue: tomato_soup_can}
shelf: {type: full}
current: {position: [-0.10, 0.0, 0.0505]}
subgoal: {position: [-0.0165, 0.0, 0.033], rpy_deg: [0, 90, 0]}
hand:
  point: [-0.033, 0.0, 0.035]
  normal: [-1, 0, 0]
  patch: {radius: 0.008, points: 4}
friction: {environment: 0.5, hand: 0.8}
cone: {model: soc}
solver: ipopt
