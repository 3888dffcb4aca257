# Rule: a distribution is gaussian, uniform, trapezoid or value.
format_version: 1
class: unknown_distribution
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      tilt: {normal: {mean: 0, sigma: 10}, units: deg}
