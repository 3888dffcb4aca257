# A coat hanger standing upright: a triangle of rods with a hook.
format_version: 1
generator: hook_frame
category: hanger
expected: hanger
count: 10
params:
  width: {uniform: [0.38, 0.46]}
  shoulder_drop: {uniform: [0.10, 0.16]}
  rod_radius: {uniform: [0.004, 0.007]}
  hook_radius: {uniform: [0.02, 0.03]}
  hook_stem: {uniform: [0.02, 0.04]}
view:
  azimuth: {uniform: [-120, -60]}   # facing the frame's plane (xz)
  elevation: {uniform: [10, 30]}
  fit: {uniform: [0.5, 0.7]}
