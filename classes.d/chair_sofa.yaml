# yaml-language-server: $schema=../schemas/class.schema.json
# A chair that seats several people side by side: a sofa, a settee, a bench with a back
# (paper 3.1 names benches and sofas among the classes a placeable and a support to ground
# describe). The seat is longer than one sitter's, so unlike chair.yaml the back is
# required: a long low surface without one is as much a coffee table as a seat, and the
# back is what says it is for sitting.
format_version: 1
class: chair
variant: sofa
primary_function: sittability
description: a seat for several people side by side, with a back
prior: 0.1
parts:
  seat:
    recognizer: placeable
    p_given_not_class: 0.3
    # level_sub_surface: a seat moulded in one piece with its back and arms,
    # or joined to them by the segmentation, is the level piece of that part.
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, level_sub_surface]
    params:
      # Two sitters at 0.45-0.5 m each make the shortest multi-seat (a loveseat's seat,
      # 1.0-1.3 m); three-seat sofas 1.5-2.0 m, four-seat and bench seats up to 2.6 m
      # (catalogue ranges). A single sitter's seat is chair.yaml's.
      length: {trapezoid: [0.8, 1.0, 2.6, 3.2], units: m}
      # Seat depth: benches 0.35-0.45 m, sofas 0.5-0.65 m, deep lounge sofas to 0.75 m;
      # the seen depth can be shorter (only the front of a cushion).
      width: {trapezoid: [0.25, 0.32, 0.75, 0.9], units: m}
      # The shortest seat (1.0 x 0.45 m) to the largest (2.6 x 0.75 m), with room for
      # what one view misses and what it adds (the seat's rounded front).
      area: {trapezoid: [0.3, 0.45, 2.0, 3.0], units: m2}
      # Sofa and bench seats: 0.38-0.46 m (15-18 in), low lounge sofas from 0.33 m; the
      # seen top of a cushion adds a few cm. Not a bar or counter height.
      height_above_ground: {trapezoid: [0.25, 0.33, 0.52, 0.62], units: m}
      tilt: {gaussian: {mean: 0, sigma: 12}, units: deg}
      max_deformation: 0.12
      clearance_above: {value: 0.25, units: m}
      # As chair.yaml: a back leaning over the rear edge, its noise strip, stray returns;
      # an object on the seat is room_for_sitter's to find.
      max_occupied_fraction: 0.3
  back_support:
    recognizer: placeable
    p_given_not_class: 0.3
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, bent_frame, cushion_rows]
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
