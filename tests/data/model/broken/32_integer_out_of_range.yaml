# Rule: whole-number parameters are whole numbers within their declared bounds.
format_version: 1
generic_part: support_to_ground
patterns:
  many_legs:
    realization: legs
    prior: 0.5
    params: {count: 20}
  some_legs:
    realization: legs
    prior: 0.5
    params: {count: 2.5}
