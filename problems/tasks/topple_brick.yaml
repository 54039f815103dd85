# A foam brick standing against the back wall must be laid down on its side in the middle.
name: foam-brick-topple
shelf:
  type: back
object:
  catalogue: foam_brick
start:
  position: [0.174, 0.0]      # 1 mm from the back wall (brick 50 mm deep)
  stable_pose: y-
goal:
  position: [0.0, 0.0]
  stable_pose: z-
seed: 4
