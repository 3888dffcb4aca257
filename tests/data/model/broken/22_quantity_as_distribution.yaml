# Rule: a quantity (a threshold) is a value, not a distribution.
format_version: 1
class: quantity_as_distribution
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      clearance_above: {gaussian: {mean: 0.3, sigma: 0.05}, units: m}
