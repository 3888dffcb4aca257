# yaml-language-server: $schema=../schemas/class.schema.json
# A low table (paper 4.3.2's table, lower): a coffee table, a side table, a children's
# table. Its top is low and small: a surface at bed height as long as a body is a bed's
# (bed.yaml), and one description for tables of every height would grade a 2 m surface
# at 0.5 m as a table as well as a bed, a joint bound of height and size one description
# cannot state (as chair_sofa.yaml for long seats).
format_version: 1
class: table
variant: low
description: a coffee table, side table or children's table
primary_function: placing things within reach of a seat
prior: 0.1
parts:
  top:
    recognizer: placeable
    p_given_not_class: 0.3
    # Not level_sub_surface: a top is one rigid board (max_deformation below), and the
    # level piece of a shell chair's or a sofa's merged part would read as a top.
    design_patterns: [single_plate, side_by_side_plates]
    params:
      # Coffee tables 0.9-1.4 m x 0.5-0.8 m, large ones to 1.6 m; square ones to 1.2 m;
      # side tables from 0.4 m; children's tables 0.6-1.2 m x 0.5-0.8 m (catalogue ranges).
      area: {trapezoid: [0.1, 0.15, 1.3, 1.8], units: m2}
      length: {trapezoid: [0.3, 0.4, 1.5, 1.8], units: m}
      width: {trapezoid: [0.25, 0.3, 1.05, 1.25], units: m}
      # Coffee tables 0.35-0.5 m, side tables to 0.6 m, children's tables 0.46-0.56 m
      # (catalogue ranges); the upper ramp meets table.yaml's lower one.
      height_above_ground: {trapezoid: [0.28, 0.35, 0.58, 0.66], units: m}
      tilt: {gaussian: {mean: 0, sigma: 6}, units: deg}
      max_deformation: 0.04
      clearance_above: {value: 0.1, units: m}
  support_to_ground:
    recognizer: support_to_ground
    p_given_not_class: 0.25
    params:
      ground_gap: {value: 5, units: cm}
      height: {trapezoid: [0.28, 0.35, 0.58, 0.66], units: m}
      leg_thickness: {uniform: [0.01, 0.6], units: m}
      # A pedestal's base spans about half the top's diameter (catalogue round tables:
      # a 1.1-1.2 m top on a 0.55-0.7 m base), a quarter of its area; inset legs and
      # trestles hold more. The stability test proper is the centre over the polygon.
      min_support_fraction: 0.25
      # ... and a body that stands on a plate (a pedestal's base, two panel ends) as much.
      min_panel_footprint_fraction: 0.25
      # A table's apron hangs 7-15 cm below its top and a desk's drawer up to 20 cm
      # (catalogue), 2 sigma of depth noise at 3.5 m more is 25 cm; panel ends and
      # pedestals go down to the floor. A wide upright face hanging deeper and ending
      # higher is the side of a box standing on something, its top taken for the top.
      max_hanging_drop: {value: 25, units: cm}
      hanging_end_height: {value: 30, units: cm}
relations:
  - {relation: connected, parts: [support_to_ground, top], p_given_class: 0.95, p_given_not_class: 0.5}
  # The bound of the support's own stability test (min_support_fraction above).
  - {relation: supports_stably, parts: [support_to_ground, top], params: {min_support_fraction: 0.25},
     p_given_class: 0.95, p_given_not_class: 0.3}
cues:
  - {from: top, give: supported_surface, to: [support_to_ground]}
