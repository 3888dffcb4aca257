# Rule: a uniform range must not be inverted (min < max).
format_version: 1
class: inverted_range
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [65, 30], units: cm}
