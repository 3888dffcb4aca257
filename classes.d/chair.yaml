# yaml-language-server: $schema=../schemas/class.schema.json
# A chair (paper 3.1, 4.3.2, fig. 11): a seat at sitting height, supported stably by a
# support to ground, with an optional back support perpendicular to and connected to
# the seat, leaving room for the sitter. A stool is a chair without a back.
format_version: 1
class: chair
primary_function: sittability
description: something a person sits on
prior: 0.1
parts:
  seat:
    recognizer: placeable
    p_given_not_class: 0.3
    # level_sub_surface: a seat moulded in one piece with its back and arms,
    # or joined to them by the segmentation, is the level piece of that part.
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, level_sub_surface]
    params:
      area: {trapezoid: [0.05, 0.09, 0.35, 0.6], units: m2}
      # One sitter's seat: 0.33-0.75 m along its longer side (wide armchairs); a longer
      # seat is for several (chair_sofa.yaml, from 0.8 m).
      length: {trapezoid: [0.25, 0.33, 0.75, 0.9], units: m}
      width: {trapezoid: [0.2, 0.28, 0.65, 0.9], units: m}
      # Chairs 0.40-0.48 m (15-19 in), low lounge and children's chairs from 0.3 m;
      # counter stools 0.61-0.66 m, bar stools 0.71-0.81 m and extra-tall ones for
      # 40-42 in bars 0.84-0.91 m (catalogue seat heights: 24-26, 28-32, 33-36 in).
      height_above_ground: {trapezoid: [0.25, 0.35, 0.62, 0.95], units: m}
      tilt: {gaussian: {mean: 0, sigma: 12}, units: deg}
      max_deformation: 0.12
      clearance_above: {value: 0.25, units: m}
      # The seat's own test stops a surface that something lies on; what leans over its
      # rear edge is the chair's: a reclined back or back cushions reach 0.1-0.15 m over
      # the seat the segmentation joins up to their foot (up to 25 % of a 0.45-0.6 m
      # deep seat's columns), the back's noise strip past the clearance box's two-sigma
      # margin (its gaussian tail, about 1 sigma deep: 1.8 cm at 3.5 m for a Kinect)
      # 3-4 % more, stray returns 3 %. An object on the seat is for room_for_sitter,
      # which knows the back: it must leave the sitter's core free.
      max_occupied_fraction: 0.3
  back_support:
    recognizer: placeable
    optional: true
    p_given_not_class: 0.3
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks, bent_frame]
    params:
      area: {trapezoid: [0.02, 0.05, 0.4, 0.7], units: m2}
      width: {trapezoid: [0.15, 0.25, 0.7, 1.0], units: m}
      # The back's centre: the lowest seats (0.25 m, children's) plus 10 cm (the `above`
      # relation below: half the lowest backrests) up to a high back's centre.
      height_above_ground: {trapezoid: [0.35, 0.5, 1.2, 1.5], units: m}
      tilt: {gaussian: {mean: 90, sigma: 20}, units: deg}
      max_deformation: 0.2
      max_attachment_gap: {value: 5, units: cm}
  support_to_ground:
    recognizer: support_to_ground
    p_given_not_class: 0.25
    design_patterns: [four_legs, three_legs, one_leg_with_base, blob, body]
    params:
      ground_gap: {value: 5, units: cm}
      # The seat's height, as above.
      height: {trapezoid: [0.25, 0.35, 0.62, 0.95], units: m}
      leg_thickness: {uniform: [0.008, 0.12], units: m}
      # Three legs inset under a square seat stand on a circle of radius r = half the
      # side less the inset; their triangle, 1.3 r², is 20 % of a 0.45 m seat with 5 cm
      # inset (a stool's round seat: 25 %). 0.15 leaves the seat seen in part room; the
      # stability proper is the centre over the polygon, with its margin.
      min_support_fraction: 0.15
      # A chair's apron or seat rail hangs 5-12 cm below the seat (catalogue), 2 sigma of
      # depth noise at 3.5 m more is 16 cm; an upholstered front goes down to its legs
      # (at most 25 cm above the floor). A wide upright face hanging deeper and ending
      # higher is the side of a box on the seat, its top taken for the seat.
      max_hanging_drop: {value: 20, units: cm}
      hanging_end_height: {value: 30, units: cm}
relations:
  - {relation: perpendicular, parts: [seat, back_support], params: {tolerance: {value: 25, units: deg}},
     p_given_class: 0.95, p_given_not_class: 0.3}
  - {relation: connected, parts: [seat, back_support], p_given_class: 0.9, p_given_not_class: 0.4}
  # A back rises from the seat: its centre at least 10 cm above the seat's (half of the
  # lowest backrests, about 20 cm tall); a face hanging below the seat is no back.
  - {relation: above, parts: [back_support, seat], params: {min_height_difference: {value: 10, units: cm}},
     p_given_class: 0.98, p_given_not_class: 0.5}
  - {relation: connected, parts: [support_to_ground, seat], p_given_class: 0.95, p_given_not_class: 0.5}
  - {relation: supports_stably, parts: [support_to_ground, seat], params: {min_support_fraction: 0.15},
     p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: seat, give: supported_surface, to: [support_to_ground]}
  - {from: seat, give: attachment, to: [back_support]}
whole_object_tests:
  # Stray returns block about 3 % of the columns over a seat (placeable's default bound);
  # the back's noise strip, which the seat's own clearance allows for, lies outside this
  # box, moved away from the back.
  - {test: room_for_sitter, parts: [seat, back_support, support_to_ground],
     params: {max_occupied_fraction: 0.03}}
