# A planar HFVC velocity QP in miniature: object twist v_o = (vx, vy, ω) and hand twist
# v_h = (vx, vy, ω); a sticking hand contact makes v_o = v_h (three equality rows). The
# objective tracks the desired object twist v_des = (0.1, 0, 0.2) with a small regulariser
# ε = 1e-3 on v_h (strict convexity):
#   minimise ‖v_o − v_des‖² + ε‖v_h‖²   subject to  v_o − v_h = 0,  |v_h| ≤ 0.15 (per entry).
# In ½xᵀPx + qᵀx + r form: P = diag(2, 2, 2, 2ε, 2ε, 2ε), q = (−2 v_des, 0), r = ‖v_des‖².
# The speed limit is active on ω: ω = 0.15, vx = 0.1/(1 + ε), vy = 0;
# objective = (0.05² + ε·0.15²) + 0.01·ε/(1 + ε) = 0.00253249000999001.
name: velocity_qp
description: "HFVC-style velocity QP: equality rows from a sticking contact, an active bound"
P:
  - [2, 0, 0, 0, 0, 0]
  - [0, 2, 0, 0, 0, 0]
  - [0, 0, 2, 0, 0, 0]
  - [0, 0, 0, 0.002, 0, 0]
  - [0, 0, 0, 0, 0.002, 0]
  - [0, 0, 0, 0, 0, 0.002]
q: [-0.2, 0, -0.4, 0, 0, 0]
r: 0.05
A:
  - [1, 0, 0, -1, 0, 0]
  - [0, 1, 0, 0, -1, 0]
  - [0, 0, 1, 0, 0, -1]
l: [0, 0, 0]
u: [0, 0, 0]
lb: [-.inf, -.inf, -.inf, -0.15, -0.15, -0.15]
ub: [.inf, .inf, .inf, 0.15, 0.15, 0.15]
reference_objective: 0.00253249000999001
