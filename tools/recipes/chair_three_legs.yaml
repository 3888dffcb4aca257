# A three-legged chair with a back.
format_version: 1
generator: legged_platform
category: chair
expected: chair
count: 10
notes: three legs and a back
params:
  top_width: {uniform: [0.40, 0.50]}
  top_depth: {uniform: [0.40, 0.48]}
  top_height: {uniform: [0.42, 0.48]}
  top_thickness: {uniform: [0.025, 0.045]}
  top_shape: {choice: [rect, round]}
  leg_count: 3
  leg_radius: {uniform: [0.015, 0.025]}
  leg_inset: {uniform: [0.03, 0.05]}
  back_height: {uniform: [0.35, 0.50]}
  back_thickness: {uniform: [0.02, 0.035]}
  back_tilt_deg: {uniform: [0, 12]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [15, 40]}
