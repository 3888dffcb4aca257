# A drinking glass: a tumbler or a stemmed glass, open at the top.
format_version: 1
generator: revolved_vessel
category: glass
expected: glass
count: 10
notes: tumbler or stemmed glass
params:
  height: {uniform: [0.07, 0.13]}
  radius: {uniform: [0.025, 0.035]}
  top_ratio: {uniform: [1.0, 1.35]}
  wall: {uniform: [0.002, 0.003]}
  bottom: {uniform: [0.006, 0.012]}
  stem_height: {choice: [0, 0, 0.06, 0.08]}
  stem_radius: 0.005
  foot_radius: {uniform: [0.03, 0.04]}
view:
  elevation: {uniform: [20, 45]}
