# Non-valid: a chair with a box standing on its seat (no room to sit).
format_version: 1
generator: legged_platform
category: chair_object_on_seat
expected: none
count: 10
notes: a box stands on the seat
params:
  top_width: {uniform: [0.40, 0.50]}
  top_depth: {uniform: [0.40, 0.48]}
  top_height: {uniform: [0.42, 0.48]}
  top_thickness: {uniform: [0.025, 0.045]}
  leg_count: {choice: [3, 4]}
  leg_radius: {uniform: [0.012, 0.022]}
  leg_inset: {uniform: [0.02, 0.04]}
  back_height: {uniform: [0.35, 0.50]}
  back_thickness: {uniform: [0.02, 0.035]}
  back_tilt_deg: {uniform: [0, 12]}
  obstacle_height: {uniform: [0.25, 0.4]}
  obstacle_width: {uniform: [0.25, 0.35]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [15, 40]}
