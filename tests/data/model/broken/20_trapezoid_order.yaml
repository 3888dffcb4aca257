# Rule: a trapezoid's corners are in order z1 <= n1 <= n2 <= z2.
format_version: 1
class: trapezoid_order
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {trapezoid: [0.25, 0.62, 0.35, 0.85], units: m}
