# A rolling pin lying on the floor: a thick cylinder with a handle at each end.
format_version: 1
generator: handled_roller
category: rolling_pin
expected: rolling_pin
count: 10
params:
  body_length: {uniform: [0.22, 0.32]}
  body_radius: {uniform: [0.025, 0.035]}
  handle_length: {uniform: [0.07, 0.11]}
  handle_radius: {uniform: [0.01, 0.015]}
view:
  azimuth: {uniform: [30, 150]}   # roughly side-on
  elevation: {uniform: [25, 50]}
