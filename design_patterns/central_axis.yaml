# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# The paper realizes a central axis "mainly by a stick, which is eventually deformed".
# A stick the segmentation cut where other parts cross it (a fuselage at the roots of
# wings lying flush with it) comes as three pieces in a line: `collinear_chain`. Only
# chains whose ends lie along the line through them are fitted (see central_axis.cpp).
format_version: 1
generic_part: central_axis
patterns:
  deformed_stick:
    realization: deformed_stick
    prior: 0.48
  straight_stick:
    realization: straight_stick
    prior: 0.32
  collinear_chain:
    realization: collinear_chain
    prior: 0.2
