# yaml-language-server: $schema=../schemas/class.schema.json
# A bench: a seat for several people side by side, narrow and at sitting height, with or
# without a back (paper 3.1 names benches among the classes a placeable and a support to
# ground describe). A long low surface without a back is as much a coffee table
# (table_low.yaml) unless it is as shallow as a seat: benches are 0.3-0.45 m deep,
# coffee tables 0.5-0.8 m (catalogue ranges), the joint bound chair_sofa.yaml cannot
# state because a sofa's seat is as deep as a coffee table.
format_version: 1
class: chair
variant: bench
primary_function: sittability
description: a narrow seat for several people side by side, back optional
prior: 0.05
parts:
  seat:
    recognizer: placeable
    p_given_not_class: 0.3
    # level_sub_surface: a seat moulded in one piece with its back and arms,
    # or joined to them by the segmentation, is the level piece of that part.
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, level_sub_surface]
    params:
      # Two sitters at 0.45-0.5 m each make the shortest bench (0.9-1.2 m), garden and
      # hall benches 1.2-2.0 m, long ones to 2.6 m (catalogue ranges).
      length: {trapezoid: [0.8, 1.0, 2.6, 3.2], units: m}
      # Seat depth: picnic benches 0.25-0.3 m, hall and garden benches 0.35-0.45 m; the
      # ramp to 0.55 m is the seen rectangle's noise at 3.5 m and a rounded front.
      width: {trapezoid: [0.22, 0.28, 0.46, 0.56], units: m}
      area: {trapezoid: [0.2, 0.3, 1.2, 1.6], units: m2}
      # Bench seats 0.40-0.48 m (as chairs: 15-19 in); low garden benches from 0.35 m.
      # Not a table's height.
      height_above_ground: {trapezoid: [0.3, 0.36, 0.5, 0.58], units: m}
      tilt: {gaussian: {mean: 0, sigma: 12}, units: deg}
      max_deformation: 0.12
      clearance_above: {value: 0.25, units: m}
      # As chair.yaml: a back leaning over the rear edge, its noise strip, stray returns;
      # an object on the seat is room_for_sitter's to find.
      max_occupied_fraction: 0.3
  back_support:
    recognizer: placeable
    optional: true
    p_given_not_class: 0.3
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks]
    params:
      # Along the seat: as long as the seat or longer (arms and corners).
      length: {trapezoid: [0.6, 0.8, 2.8, 3.4], units: m}
      # Its height above the seat: 0.2 m (a bench's rail) to 0.6 m (high-backed sofas).
      width: {trapezoid: [0.15, 0.2, 0.7, 1.0], units: m}
      area: {trapezoid: [0.08, 0.15, 1.6, 2.6], units: m2}
      height_above_ground: {trapezoid: [0.4, 0.5, 1.1, 1.4], units: m}
      tilt: {gaussian: {mean: 90, sigma: 20}, units: deg}
      max_deformation: 0.2
      max_attachment_gap: {value: 5, units: cm}
  support_to_ground:
    recognizer: support_to_ground
    p_given_not_class: 0.25
    design_patterns: [four_legs, three_legs, blob, body]
    params:
      ground_gap: {value: 5, units: cm}
      height: {trapezoid: [0.25, 0.33, 0.52, 0.62], units: m}
      # Sofa feet are 2-8 cm thick; bench legs and end panels up to 12 cm.
      leg_thickness: {uniform: [0.008, 0.12], units: m}
      min_support_fraction: 0.2
      # A bench or settee on two panel ends stands on their width, inset 0.1-0.3 m from
      # its ends and narrower than its seat (catalogue benches: 1.2-2 m seats on panels
      # 0.3-0.4 m deep): the panels' footprint holds a third to a half of the seat, and
      # the far panel is often unseen. As table.yaml's panel ends.
      min_panel_footprint_fraction: 0.25
relations:
  - {relation: perpendicular, parts: [seat, back_support], params: {tolerance: {value: 25, units: deg}},
     p_given_class: 0.95, p_given_not_class: 0.3}
  - {relation: connected, parts: [seat, back_support], p_given_class: 0.9, p_given_not_class: 0.4}
  # As chair.yaml: a back rises at least 10 cm above the seat's centre.
  - {relation: above, parts: [back_support, seat], params: {min_height_difference: {value: 10, units: cm}},
     p_given_class: 0.98, p_given_not_class: 0.5}
  - {relation: connected, parts: [support_to_ground, seat], p_given_class: 0.95, p_given_not_class: 0.5}
  - {relation: supports_stably, parts: [support_to_ground, seat], params: {min_support_fraction: 0.2},
     p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: seat, give: supported_surface, to: [support_to_ground]}
  - {from: seat, give: attachment, to: [back_support]}
whole_object_tests:
  - {test: room_for_sitter, parts: [seat, back_support, support_to_ground],
     params: {max_occupied_fraction: 0.03}}
