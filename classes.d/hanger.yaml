# yaml-language-server: $schema=../schemas/class.schema.json
# A clothes hanger: a horizontal bar the garment hangs from, and a hook (a one-sided
# handle) above it to hang the hanger by.
format_version: 1
class: hanger
primary_function: hanging clothes
prior: 0.03
parts:
  bar:
    recognizer: central_axis
    # one piece: a bar or shaft the segmentation cut is not looked for yet
    design_patterns: [deformed_stick, straight_stick]
    p_given_not_class: 0.4
    params:
      length: {trapezoid: [0.25, 0.32, 0.5, 0.6], units: m}
      thickness: {trapezoid: [0.002, 0.003, 0.04, 0.06], units: m}
      tilt: {gaussian: {mean: 90, sigma: 15}, units: deg}
      max_deformation: 0.3
  hook:
    recognizer: handle
    design_patterns: [one_sided]
    params:
      grasp_length: {trapezoid: [0.03, 0.05, 0.12, 0.15], units: m}
      grasp_thickness: {trapezoid: [0.002, 0.003, 0.015, 0.02], units: m}
relations:
  - {relation: above, parts: [hook, bar], p_given_class: 0.95, p_given_not_class: 0.5}
  - {relation: connected, parts: [hook, bar], p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: bar, give: attachment, to: [hook]}
