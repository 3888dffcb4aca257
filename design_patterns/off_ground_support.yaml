# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# An in-the-air support is realized by two wings of the same size and surface that
# share a normal (paper 4.3.1).
format_version: 1
generic_part: off_ground_support
patterns:
  two_wings:
    realization: wing_pair
    prior: 1.0
