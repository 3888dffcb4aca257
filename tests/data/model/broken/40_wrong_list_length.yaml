# Rule: uniform takes two numbers and trapezoid four.
format_version: 1
class: wrong_list_length
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      height_above_ground: {uniform: [0.3], units: m}
      area: {trapezoid: [0.05, 0.09, 0.35], units: m2}
