# yaml-language-server: $schema=../schemas/class.schema.json
# A bag: a soft container carried by a two-sided handle (a strap) above its opening.
format_version: 1
class: bag
primary_function: carrying things
prior: 0.03
parts:
  body:
    recognizer: container
    p_given_not_class: 0.3
    params:
      height: {trapezoid: [0.1, 0.15, 0.5, 0.7], units: m}
      diameter: {trapezoid: [0.15, 0.2, 0.6, 0.8], units: m}
      aperture_tilt: {gaussian: {mean: 0, sigma: 30}, units: deg}
      require_aperture: false
  strap:
    recognizer: handle
    design_patterns: [two_sided]
    params:
      grasp_length: {trapezoid: [0.08, 0.12, 0.5, 0.7], units: m}
      grasp_thickness: {trapezoid: [0.003, 0.005, 0.04, 0.05], units: m}
      offset: {trapezoid: [0.03, 0.05, 0.4, 0.6], units: m}
relations:
  - {relation: above, parts: [strap, body], p_given_class: 0.9, p_given_not_class: 0.4}
  - {relation: connected, parts: [strap, body], p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: body, give: attachment, to: [strap]}
