# The contact force closest to f_des = (2, 0, 1) inside a Coulomb friction cone with μ = 0.5,
# as an exact second-order cone (not a pyramid):
#   minimise ½‖f − f_des‖²   subject to  ‖(f_x, f_y)‖ ≤ 0.5 f_z,  f_z ≤ 2.
# The optimum lies on the cone: the projection of (2, 1) onto the 2-d cone |a| ≤ 0.5 b is
# f = (0.8, 0, 1.6); objective ½(1.2² + 0.6²) = 0.9. Backends without cones report
# `unsupported` for this file.
name: friction_cone
description: "projection onto a friction cone (second-order cone constraint)"
P: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
q: [-2, 0, -1]
r: 2.5
ub: [.inf, .inf, 2]
cones:
  - G: [[1, 0, 0], [0, 1, 0]]   # ‖G f + h‖ ≤ cᵀf + d
    h: [0, 0]
    c: [0, 0, 0.5]
    d: 0
reference_objective: 0.9
