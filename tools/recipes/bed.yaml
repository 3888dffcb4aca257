# A bed: a thick mattress on short legs with a headboard from the floor.
format_version: 1
generator: legged_platform
category: bed
expected: bed
count: 10
notes: mattress on four short legs, headboard
params:
  top_width: {uniform: [0.9, 1.6]}
  top_depth: {uniform: [1.9, 2.1]}
  top_height: {uniform: [0.45, 0.6]}
  top_thickness: {uniform: [0.2, 0.3]}
  leg_count: 4
  leg_radius: {uniform: [0.025, 0.04]}
  leg_inset: {uniform: [0.04, 0.08]}
  back_height: {uniform: [0.3, 0.6]}
  back_thickness: {uniform: [0.04, 0.08]}
  back_tilt_deg: 0
  back_from_floor: true
view:
  elevation: {uniform: [25, 45]}
  azimuth: {uniform: [-160, -20]}
