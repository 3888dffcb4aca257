# yaml-language-server: $schema=../schemas/class.schema.json
# A table (paper 4.3.2): a flat, undeformed top at table height held stably by a
# support to ground.
format_version: 1
class: table
primary_function: placing things at working height
prior: 0.1
parts:
  top:
    recognizer: placeable
    p_given_not_class: 0.3
    # Not level_sub_surface: a top is one rigid board (max_deformation below), and the
    # level piece of a shell chair's or a sofa's merged part would read as a top.
    design_patterns: [single_plate, side_by_side_plates]
    params:
      area: {trapezoid: [0.15, 0.25, 3.0, 5.0], units: m2}
      length: {trapezoid: [0.4, 0.55, 2.5, 3.5], units: m}
      # The top's short side: coffee tables 0.4-0.7 m, desks 0.6-0.8 m, dining tables
      # 0.8-1.1 m (a place setting of about 0.4 m each side and a shared middle),
      # square tables for eight about 1.2-1.5 m (catalogue ranges). A surface wider
      # than that is a double bed's (1.4-2.0 m).
      width: {trapezoid: [0.3, 0.4, 1.25, 1.6], units: m}
      # Dining tables and desks 0.72-0.76 m (EN 527-1 fixed desks 0.74 m +- 2 cm; dining
      # 0.72-0.78 m), counter 0.9 m and bar tables 1.05 m; the ramp below 0.68 m is the
      # seen top's noise at 3.5 m (2 sigma, 4 cm) and low work tables. A top lower than
      # that is table_low.yaml's: coffee and children's tables, which are small.
      height_above_ground: {trapezoid: [0.58, 0.66, 0.85, 1.1], units: m}
      tilt: {gaussian: {mean: 0, sigma: 6}, units: deg}
      max_deformation: 0.04
      clearance_above: {value: 0.1, units: m}
  support_to_ground:
    recognizer: support_to_ground
    p_given_not_class: 0.25
    params:
      ground_gap: {value: 5, units: cm}
      height: {trapezoid: [0.58, 0.66, 0.85, 1.1], units: m}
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
