# Rule: a gaussian's sigma must be > 0 (zero and negative both fail).
format_version: 1
class: sigma_not_positive
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      tilt: {gaussian: {mean: 0, sigma: 0}, units: deg}
      area: {gaussian: {mean: 0.16, sigma: -0.06}, units: m2}
