# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# The paper realizes a central axis "mainly by a stick, which is eventually deformed".
# A stick the segmentation cut where other parts cross it (a fuselage at the roots of
# wings lying flush with it) comes as three pieces in a line: the `collinear_chain`
# realization reads it, but fitting every chain of three connected parts costs up to
# 0.8 s on furniture of many large parts, so no bundled pattern uses it yet.
format_version: 1
generic_part: central_axis
patterns:
  deformed_stick:
    realization: deformed_stick
    prior: 0.6
  straight_stick:
    realization: straight_stick
    prior: 0.4
