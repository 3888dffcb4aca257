# A plate: a shallow dish lying on the floor.
format_version: 1
generator: revolved_dish
category: plate
expected: plate
count: 10
params:
  radius: {uniform: [0.10, 0.14]}
  base_radius: {uniform: [0.05, 0.08]}
  height: {uniform: [0.015, 0.03]}
  thickness: {uniform: [0.003, 0.005]}
view:
  elevation: {uniform: [35, 60]}
