# An open umbrella standing on its handle.
format_version: 1
generator: canopy_shaft
category: umbrella
expected: umbrella
count: 10
params:
  shaft_length: {uniform: [0.6, 0.8]}
  shaft_radius: {uniform: [0.006, 0.009]}
  canopy_radius: {uniform: [0.4, 0.55]}
  canopy_height: {uniform: [0.15, 0.28]}
  handle_length: {uniform: [0.1, 0.14]}
  handle_radius: {uniform: [0.012, 0.018]}
view:
  elevation: {uniform: [10, 30]}
