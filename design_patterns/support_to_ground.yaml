# yaml-language-server: $schema=../schemas/design_pattern.schema.json
# Popular realizations of a support to ground (paper 3.3, fig. 10): four legs are
# more common than three, and ten legs are not a chair's design pattern at all.
format_version: 1
generic_part: support_to_ground
description: what holds a part stably at a height above the ground
patterns:
  # Up to two legs of four (one of three) may stand where the sensor cannot see, behind
  # the seen legs or the seat; their places must not have been seen empty.
  four_legs:
    realization: legs
    prior: 0.45
    params: {count: 4, max_hidden: 2}
  three_legs:
    realization: legs
    prior: 0.2
    params: {count: 3, max_hidden: 1}
  one_leg_with_base:
    realization: leg_with_base
    prior: 0.15
    params:
      max_centre_offset: {value: 5, units: cm}
  blob:
    realization: blob
    prior: 0.1
    params: {min_footprint_fraction: 0.5}
  # Side panels, a plinth or an upholstered base (a sofa's front and arms, a bed's panel
  # ends, a desk's pedestals): what hangs below the surface, joined to it, down to the
  # ground. Half of the surface over its footprint, as for a blob.
  # An upholstered base on short feet set back under it hides them from a sensor that
  # looks down: its lowest point floats by the feet's height, 5-20 cm on sofas, armchairs
  # and bed frames (catalogue leg heights). ground_gap already allows 5 cm above the band
  # removed with the floor: 15 cm more. The floor must not be seen under it (closed body).
  body:
    realization: body
    prior: 0.1
    params:
      min_footprint_fraction: 0.5
      max_hidden_foot_height: {value: 15, units: cm}
