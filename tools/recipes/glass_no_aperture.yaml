# Non-valid: a glass closed at the top (nothing can be poured in).
format_version: 1
generator: revolved_vessel
category: glass_no_aperture
expected: none
count: 10
notes: a lid closes the aperture
params:
  height: {uniform: [0.07, 0.13]}
  radius: {uniform: [0.025, 0.035]}
  top_ratio: {uniform: [1.0, 1.35]}
  wall: {uniform: [0.002, 0.003]}
  bottom: {uniform: [0.006, 0.012]}
  stem_height: {choice: [0, 0, 0.06]}
  foot_radius: {uniform: [0.03, 0.04]}
  lid: true
view:
  elevation: {uniform: [30, 55]}
