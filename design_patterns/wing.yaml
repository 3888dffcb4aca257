# yaml-language-server: $schema=../schemas/design_pattern.schema.json
format_version: 1
generic_part: wing
patterns:
  plate:
    realization: single_plate
    prior: 1.0
