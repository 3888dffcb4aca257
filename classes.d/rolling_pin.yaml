# yaml-language-server: $schema=../schemas/class.schema.json
# A rolling pin: a straight cylindrical roller with a handle at each end.
format_version: 1
class: rolling_pin
primary_function: rolling dough flat
prior: 0.03
parts:
  roller:
    recognizer: central_axis
    design_patterns: [straight_stick]
    p_given_not_class: 0.3
    params:
      length: {trapezoid: [0.15, 0.2, 0.45, 0.55], units: m}
      thickness: {trapezoid: [0.03, 0.04, 0.08, 0.1], units: m}
      tilt: {gaussian: {mean: 90, sigma: 10}, units: deg}
      max_deformation: 0.05
  left_handle:
    recognizer: handle
    design_patterns: [one_sided]
    params:
      grasp_length: {trapezoid: [0.05, 0.07, 0.15, 0.2], units: m}
      grasp_thickness: {trapezoid: [0.015, 0.02, 0.04, 0.05], units: m}
      attach_at_ends: true  # the handles continue the roller's axis
  right_handle:
    recognizer: handle
    design_patterns: [one_sided]
    params:
      grasp_length: {trapezoid: [0.05, 0.07, 0.15, 0.2], units: m}
      grasp_thickness: {trapezoid: [0.015, 0.02, 0.04, 0.05], units: m}
      attach_at_ends: true  # the handles continue the roller's axis
relations:
  - {relation: parallel, parts: [left_handle, right_handle], p_given_class: 0.9, p_given_not_class: 0.4}
  - {relation: similar_size, parts: [left_handle, right_handle], p_given_class: 0.9, p_given_not_class: 0.4}
cues:
  - {from: roller, give: attachment, to: [left_handle, right_handle]}
whole_object_tests:
  - {test: all_connected_to, parts: [roller]}
