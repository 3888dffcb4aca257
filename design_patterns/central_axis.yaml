# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# The paper realizes a central axis "mainly by a stick, which is eventually deformed".
format_version: 1
generic_part: central_axis
patterns:
  deformed_stick:
    realization: deformed_stick
    prior: 0.6
  straight_stick:
    realization: straight_stick
    prior: 0.4
