# yaml-language-server: $schema=../schemas/design_pattern.schema.json
format_version: 1
generic_part: leg
patterns:
  single_stick:
    realization: single_stick
    prior: 0.8
  joined_sticks:
    realization: joined_sticks
    prior: 0.2
    params: {max_members: 3}
