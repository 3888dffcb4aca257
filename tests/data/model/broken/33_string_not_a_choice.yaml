# Rule: a string parameter takes one of its declared choices.
format_version: 1
generic_part: placeable
patterns:
  side_by_side_planks:
    realization: side_by_side
    prior: 1.0
    params: {members: planks}
