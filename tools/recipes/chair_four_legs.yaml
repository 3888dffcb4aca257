# A four-legged chair with a back (the paper's basic chair).
format_version: 1
generator: legged_platform
category: chair
expected: chair
count: 10
notes: four legs and a back
params:
  top_width: {uniform: [0.40, 0.50]}
  top_depth: {uniform: [0.40, 0.48]}
  top_height: {uniform: [0.42, 0.48]}
  top_thickness: {uniform: [0.025, 0.045]}
  leg_count: 4
  leg_radius: {uniform: [0.012, 0.022]}
  leg_inset: {uniform: [0.02, 0.04]}
  back_height: {uniform: [0.35, 0.50]}
  back_thickness: {uniform: [0.02, 0.035]}
  back_tilt_deg: {uniform: [0, 12]}
view:
  azimuth: {uniform: [-150, -30]}   # the front (-y side) in view
  elevation: {uniform: [15, 40]}
  fit: {uniform: [0.45, 0.65]}
