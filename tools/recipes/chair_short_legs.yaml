# Non-valid: a chair whose front legs stop short of the floor (they cannot reach the ground).
format_version: 1
generator: legged_platform
category: chair_short_legs
expected: none
count: 10
notes: two front legs end above the floor
params:
  top_width: {uniform: [0.40, 0.50]}
  top_depth: {uniform: [0.40, 0.48]}
  top_height: {uniform: [0.42, 0.48]}
  top_thickness: {uniform: [0.025, 0.045]}
  leg_count: 4
  short_legs: 2
  short_by: {uniform: [0.08, 0.2]}
  leg_radius: {uniform: [0.012, 0.022]}
  leg_inset: {uniform: [0.02, 0.04]}
  back_height: {uniform: [0.35, 0.50]}
  back_thickness: {uniform: [0.02, 0.035]}
  back_tilt_deg: {uniform: [0, 12]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [10, 30]}
