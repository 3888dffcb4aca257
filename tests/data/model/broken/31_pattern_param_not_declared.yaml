# Rule: a design pattern may only set parameters its realization declares.
format_version: 1
generic_part: support_to_ground
patterns:
  four_legs:
    realization: legs
    prior: 1.0
    params: {count: 4, leg_colour: brown}
