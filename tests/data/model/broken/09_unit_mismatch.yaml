# Rule: units must fit the parameter (a height is a length, not an angle).
format_version: 1
class: unit_mismatch
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [30, 65], units: deg}
