# A mug with a non-cylindrical body: tapered or bulging.
format_version: 1
generator: revolved_vessel
category: mug
expected: mug
visible_part: handle
count: 10
notes: tapered or bulging body
params:
  height: {uniform: [0.08, 0.11]}
  radius: {uniform: [0.032, 0.042]}
  top_ratio: {uniform: [0.8, 1.3]}
  bulge: {uniform: [-0.006, 0.012]}
  wall: {uniform: [0.004, 0.006]}
  handle: true
  handle_center: {uniform: [0.5, 0.6]}
  handle_span: {uniform: [0.045, 0.06]}
  handle_reach: {uniform: [0.025, 0.035]}
  handle_thickness: {uniform: [0.005, 0.007]}
view:
  azimuth: {uniform: [-80, 80]}
  elevation: {uniform: [20, 45]}
