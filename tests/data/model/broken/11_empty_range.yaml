# Rule: a uniform range must not be empty.
format_version: 1
class: empty_range
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [0.4, 0.4], units: m}
