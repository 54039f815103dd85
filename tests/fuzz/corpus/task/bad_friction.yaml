shelf:
  type: full
  friction: -0.2
object:
  catalogue: gelatin_box
start:
  position: [0.0, 0.0]
goal:
  position: [0.05, 0.0]
