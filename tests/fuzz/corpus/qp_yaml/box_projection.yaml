# Projection of the point c = (2, -3, 0.5) onto the box [-1, 1]^3:
#   minimise ½‖x − c‖² = ½xᵀx − cᵀx + ½‖c‖²   subject to  −1 ≤ x ≤ 1.
# Two bounds are active at the optimum x = (1, −1, 0.5); objective ½(1² + 2²) = 2.5.
name: box_projection
description: "projection onto a box: two active bounds"
P: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
q: [-2, 3, -0.5]
r: 6.625             # ½‖c‖², so that the objective is the squared distance / 2
lb: [-1, -1, -1]
ub: [1, 1, 1]
reference_objective: 2.5
