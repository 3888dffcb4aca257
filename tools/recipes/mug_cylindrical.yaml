# A mug with a cylindrical body and a loop handle on its side.
format_version: 1
generator: revolved_vessel
category: mug
expected: mug
visible_part: handle
count: 10
notes: cylindrical body
params:
  height: {uniform: [0.085, 0.11]}
  radius: {uniform: [0.036, 0.045]}
  top_ratio: 1
  wall: {uniform: [0.004, 0.006]}
  handle: true
  handle_center: {uniform: [0.5, 0.6]}
  handle_span: {uniform: [0.05, 0.065]}
  handle_reach: {uniform: [0.025, 0.035]}
  handle_thickness: {uniform: [0.005, 0.007]}
view:
  azimuth: {uniform: [-60, 60]}   # the handle (at +x) mostly in view
  elevation: {uniform: [20, 45]}
