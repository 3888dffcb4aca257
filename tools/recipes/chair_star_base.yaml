# An office chair: one leg (a column) on a five-armed star base.
format_version: 1
generator: legged_platform
category: chair
expected: chair
count: 10
notes: one leg with a star base
params:
  top_width: {uniform: [0.44, 0.52]}
  top_depth: {uniform: [0.42, 0.50]}
  top_height: {uniform: [0.42, 0.52]}
  top_thickness: {uniform: [0.05, 0.08]}
  support: star_base
  column_radius: {uniform: [0.02, 0.03]}
  star_arms: 5
  star_radius: {uniform: [0.26, 0.33]}
  star_arm_thickness: {uniform: [0.025, 0.04]}
  back_height: {uniform: [0.40, 0.55]}
  back_thickness: {uniform: [0.04, 0.07]}
  back_tilt_deg: {uniform: [5, 15]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [15, 40]}
