# Rule: a parameter with a dimension needs units.
format_version: 1
class: missing_units
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [0.3, 0.65]}
