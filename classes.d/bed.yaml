# yaml-language-server: $schema=../schemas/class.schema.json
# A bed: a large placeable (the mattress) for lying on, low above the ground, with an
# optional headboard, held by a support to ground (paper 3.1 names beds among the
# furniture classes placeables and supports describe).
format_version: 1
class: bed
primary_function: lying down
prior: 0.05
parts:
  mattress:
    recognizer: placeable
    p_given_not_class: 0.2
    # level_sub_surface: a mattress moulded in one piece with its headboard or rails,
    # or joined to them by the segmentation, is the level piece of that part.
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, level_sub_surface]
    params:
      area: {trapezoid: [1.0, 1.5, 4.5, 6.0], units: m2}
      length: {trapezoid: [1.6, 1.85, 2.3, 2.6], units: m}
      width: {trapezoid: [0.7, 0.85, 2.1, 2.4], units: m}
      height_above_ground: {trapezoid: [0.15, 0.3, 0.7, 0.9], units: m}
      tilt: {gaussian: {mean: 0, sigma: 8}, units: deg}
      max_deformation: 0.1
      clearance_above: {value: 0.3, units: m}
  headboard:
    recognizer: placeable
    optional: true
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks]
    params:
      width: {trapezoid: [0.6, 0.8, 2.2, 2.5], units: m}
      tilt: {gaussian: {mean: 90, sigma: 15}, units: deg}
  support_to_ground:
    recognizer: support_to_ground
    params:
      # A foot's seen lower end within 5 cm of the floor band, as for chairs and tables:
      # the same sensor, the same noise at 3-4 m.
      ground_gap: {value: 5, units: cm}
      height: {trapezoid: [0.15, 0.3, 0.7, 0.9], units: m}
relations:
  # What carries the mattress touches it, as a chair's support touches its seat.
  - {relation: connected, parts: [support_to_ground, mattress], p_given_class: 0.95, p_given_not_class: 0.5}
  # Half of the mattress over the support's polygon: the bound the support's own
  # stability test uses (a frame's or a body's footprint).
  - {relation: supports_stably, parts: [support_to_ground, mattress], params: {min_support_fraction: 0.5},
     p_given_class: 0.95, p_given_not_class: 0.3}
  - {relation: perpendicular, parts: [mattress, headboard], p_given_class: 0.9, p_given_not_class: 0.3}
  - {relation: connected, parts: [mattress, headboard], p_given_class: 0.85, p_given_not_class: 0.4}
cues:
  - {from: mattress, give: supported_surface, to: [support_to_ground]}
  - {from: mattress, give: attachment, to: [headboard]}
