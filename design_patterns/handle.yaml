# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# A handle is attached on both ends (a mug's loop, a bag's strap) or on one end (a pan,
# an umbrella's crook, a hanger's hook).
format_version: 1
generic_part: handle
patterns:
  two_sided:
    realization: two_sided
    prior: 0.7
  one_sided:
    realization: one_sided
    prior: 0.3
