# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# Vertical stability needs one small wing; horizontal stability two similar small
# wings (paper 4.3.1). A class picks the one it needs with design_patterns.
format_version: 1
generic_part: stabilizer
patterns:
  vertical_fin:
    realization: single_fin
    prior: 0.5
  horizontal_pair:
    realization: fin_pair
    prior: 0.5
    params:
      max_size_ratio: 1.6
      max_normal_angle: {value: 15, units: deg}
