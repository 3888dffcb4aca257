# Non-valid: a mug whose handle opening is filled (no room for the fingers).
format_version: 1
generator: revolved_vessel
category: mug_handle_blocked
expected: none
visible_part: handle
count: 10
notes: a plate fills the handle opening
params:
  height: {uniform: [0.085, 0.11]}
  radius: {uniform: [0.036, 0.045]}
  top_ratio: {uniform: [0.9, 1.15]}
  wall: {uniform: [0.004, 0.006]}
  handle: true
  handle_blocked: true
  handle_center: {uniform: [0.5, 0.6]}
  handle_span: {uniform: [0.05, 0.065]}
  handle_reach: {uniform: [0.025, 0.035]}
  handle_thickness: {uniform: [0.005, 0.007]}
view:
  azimuth: {uniform: [-60, 60]}
  elevation: {uniform: [20, 45]}
