# yaml-language-server: $schema=../schemas/class.schema.json
# An umbrella: a shaft (a central axis) holding a canopy over the person or the place
# it shelters, with a handle or a base. The canopy is what shelters: a shaft alone is
# any upright rod (a lamp's stem, a pedestal's column, a cone), so it is required. A
# closed umbrella is recognized only when its furled canopy is found as the canopy.
format_version: 1
class: umbrella
primary_function: sheltering from rain or sun
prior: 0.03
parts:
  shaft:
    recognizer: central_axis
    # one piece: a bar or shaft the segmentation cut is not looked for yet
    design_patterns: [deformed_stick, straight_stick]
    p_given_not_class: 0.4
    params:
      length: {trapezoid: [0.4, 0.6, 2.4, 3.0], units: m}
      thickness: {trapezoid: [0.01, 0.015, 0.12, 0.2], units: m}
      tilt: {gaussian: {mean: 0, sigma: 20}, units: deg}
      max_deformation: 0.1
  canopy:
    recognizer: placeable
    # panels: the gores of a canopy the segmentation split at its ribs.
    design_patterns: [single_plate, panels]
    params:
      area: {trapezoid: [0.15, 0.25, 8.0, 12.0], units: m2}  # visible: about half the canopy
      height_above_ground: {trapezoid: [0.5, 0.8, 2.5, 3.0], units: m}
      tilt: {gaussian: {mean: 0, sigma: 20}, units: deg}
      max_deformation: 0.5
      # A canopy sheds rain: it slopes from its centre, a dome or a cone of at least
      # about 7 deg (a cone's deformation is 0.118 tan(slope): 0.015); a flat top on a
      # pedestal is a table's.
      min_deformation: 0.015
relations:
  - {relation: above, parts: [canopy, shaft], p_given_class: 0.95, p_given_not_class: 0.5}
  - {relation: connected, parts: [shaft, canopy], p_given_class: 0.9, p_given_not_class: 0.4}
  # The shaft is the canopy's central axis: it meets the canopy near its centre (a
  # table's leg meets its top near an edge).
  - {relation: supports_stably, parts: [shaft, canopy],
     params: {max_centre_offset: {value: 20, units: cm}, min_support_fraction: 0},
     p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: shaft, give: attachment, to: [canopy]}
whole_object_tests:
  # An umbrella is its shaft and canopy: a stool's leg and seat are not one.
  - {test: explains_object, parts: [shaft], params: {min_fraction: 0.7}}
