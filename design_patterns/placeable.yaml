# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# Popular realizations of a placeable (paper 3.2, fig. 9): one plate, or plates or
# sticks side by side in one surface (slats of a bench, boards of a table).
format_version: 1
generic_part: placeable
patterns:
  single_plate:
    realization: single_plate
    prior: 0.69
  # A seat moulded in one shell with its back and arms, or one the segmentation joined to
  # its back or legs: the level piece of a part that is also other surfaces.
  level_sub_surface:
    realization: level_sub_surface
    prior: 0.05
  side_by_side_plates:
    realization: side_by_side
    prior: 0.13
    params:
      members: plates
      max_gap: {value: 3, units: cm}
  # A back bent from one piece: a bentwood loop, a moulded shell curving round the sitter.
  bent_frame:
    realization: bent_frame
    prior: 0.04
  side_by_side_sticks:
    realization: side_by_side
    prior: 0.03
    params:
      members: sticks
      min_members: 3
      max_gap: {value: 2, units: cm}
  # An upholstered back in rows: a back cushion and the roll above it, each seen as a
  # wide strip along the seat (sofas, settees). Two rows make a surface where slats need
  # three: the members are as wide as the surface is tall over two, not slats.
  cushion_rows:
    realization: side_by_side
    prior: 0.02
    params:
      members: sticks
      min_members: 2
      max_gap: {value: 2, units: cm}
  # Panels meeting at creases in one surface that sheds what falls on it: an umbrella's
  # canopy, whose gores the segmentation splits at the ribs, 30-45 deg apart in slope and
  # azimuth on a dome or cone. Up to 60 deg between neighbours, no height step between
  # them, each leaning away from the centre (a shell's seat and back lean together).
  panels:
    realization: side_by_side
    prior: 0.02
    params:
      members: plates
      max_gap: {value: 3, units: cm}
      max_member_angle: {value: 60, units: deg}
      sheds_outward: true
  # A dish lying on the support: its well rests on it within the depth noise, so that the
  # support plane takes it and the rim alone is seen as a part, a ring round the well.
  rim_ring:
    realization: rim_ring
    prior: 0.02
