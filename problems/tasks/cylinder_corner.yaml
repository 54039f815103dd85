# A tomato soup can in the back-left corner of a shelf without a top, to be brought upright to
# the front middle.
name: soup-can-out-of-the-corner
shelf:
  type: corner_left
  inner_size: [0.40, 0.60, 0.35]
object:
  catalogue: tomato_soup_can
start:
  position: [0.166, 0.266]   # 1 mm from the back and left walls (radius 33 mm)
  stable_pose: z-
goal:
  position: [-0.10, 0.0]
  stable_pose: z-
seed: 2
