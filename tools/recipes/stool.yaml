# A stool: a backless chair (expected chair, as in the paper).
format_version: 1
generator: legged_platform
category: stool
expected: chair
count: 10
notes: backless seat on three or four legs
params:
  top_width: {uniform: [0.30, 0.40]}
  top_depth: {uniform: [0.30, 0.40]}
  top_height: {uniform: [0.45, 0.75]}
  top_thickness: {uniform: [0.03, 0.05]}
  top_shape: {choice: [rect, round]}
  leg_count: {choice: [3, 4]}
  leg_radius: {uniform: [0.012, 0.02]}
  leg_inset: {uniform: [0.02, 0.04]}
  back_height: 0
