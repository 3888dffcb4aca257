# Non-valid: an airplane without its vertical stabilizer.
format_version: 1
generator: winged_fuselage
category: airplane_no_vertical_stabilizer
expected: none
count: 10
params:
  length: {uniform: [0.3, 0.5]}
  fuselage_radius: {uniform: [0.022, 0.035]}
  wingspan: {uniform: [0.3, 0.5]}
  wing_chord: {uniform: [0.05, 0.08]}
  wing_thickness: {uniform: [0.006, 0.01]}
  wing_position: {uniform: [0.35, 0.45]}
  wing_sweep_deg: {uniform: [0, 25]}
  stabilizer_chord: {uniform: [0.035, 0.05]}
  stabilizer_span: {uniform: [0.12, 0.18]}
  vertical_stabilizer: false
view:
  elevation: {uniform: [25, 50]}
