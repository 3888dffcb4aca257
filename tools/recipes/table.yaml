# A table: a large top on four legs.
format_version: 1
generator: legged_platform
category: table
expected: table
count: 10
notes: four legs, no back
params:
  top_width: {uniform: [0.8, 1.6]}
  top_depth: {uniform: [0.6, 0.9]}
  top_height: {uniform: [0.70, 0.78]}
  top_thickness: {uniform: [0.025, 0.05]}
  top_shape: rect
  leg_count: 4
  leg_radius: {uniform: [0.02, 0.035]}
  leg_inset: {uniform: [0.04, 0.08]}
  back_height: 0
view:
  elevation: {uniform: [25, 45]}
