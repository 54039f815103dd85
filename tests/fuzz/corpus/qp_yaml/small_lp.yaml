# A linear program (P = 0), the degenerate end of the QP family:
#   minimise x1 + x2   subject to  x1 + 2 x2 ≥ 2,  3 x1 + x2 ≥ 3,  x ≥ 0.
# Both rows are active at the optimum x = (0.8, 0.6); objective 1.4. Backends that need a
# strictly convex or least-squares objective (shelfplan-gi, ceres) report `unsupported`.
name: small_lp
description: "a 2-variable LP with two active inequality rows"
q: [1, 1]
A:
  - [1, 2]
  - [3, 1]
l: [2, 3]
u: [.inf, .inf]
lb: [0, 0]
reference_objective: 1.4
