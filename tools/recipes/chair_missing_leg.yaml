# Non-valid: a four-legged chair with one leg missing (it cannot stand stably).
format_version: 1
generator: legged_platform
category: chair_missing_leg
expected: none
count: 10
notes: front-left leg removed
params:
  top_width: {uniform: [0.40, 0.50]}
  top_depth: {uniform: [0.40, 0.48]}
  top_height: {uniform: [0.42, 0.48]}
  top_thickness: {uniform: [0.025, 0.045]}
  leg_count: 4
  missing_legs: 1
  leg_radius: {uniform: [0.012, 0.022]}
  leg_inset: {uniform: [0.02, 0.04]}
  back_height: {uniform: [0.35, 0.50]}
  back_thickness: {uniform: [0.02, 0.035]}
  back_tilt_deg: {uniform: [0, 12]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [15, 40]}
