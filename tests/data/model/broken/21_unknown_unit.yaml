# Rule: units must be known.
format_version: 1
class: unknown_unit
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [1, 2], units: ft}
