# yaml-language-server: $schema=../schemas/class.schema.json
# A mug (paper 4.3.2): a container that holds a drink, with a handle to grasp it. The
# handle needs free space for the fingers: a blocked handle makes a non-valid mug.
format_version: 1
class: mug
primary_function: drinking from a hot drink's container held by a handle
prior: 0.1
parts:
  container:
    recognizer: container
    # one drinks from an open vessel: a closed body is no container of a drink
    design_patterns: [cylinder, convex_concave_pair]
    p_given_not_class: 0.3
    params:
      height: {trapezoid: [0.05, 0.07, 0.15, 0.2], units: m}
      diameter: {trapezoid: [0.05, 0.065, 0.12, 0.15], units: m}
      capacity: {trapezoid: [80, 150, 900, 1600], units: ml}
      aperture_tilt: {gaussian: {mean: 0, sigma: 20}, units: deg}
  handle:
    recognizer: handle
    p_given_not_class: 0.15
    params:
      grasp_length: {trapezoid: [0.025, 0.04, 0.12, 0.15], units: m}
      grasp_thickness: {trapezoid: [0.003, 0.005, 0.025, 0.035], units: m}
      offset: {trapezoid: [0.01, 0.015, 0.05, 0.07], units: m}
      finger_clearance: {value: 1.2, units: cm}
relations:
  - {relation: connected, parts: [handle, container], params: {max_gap: {value: 1.5, units: cm}},
     p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: container, give: attachment, to: [handle]}
