# A blob-like seat: armchair or small couch of rounded blocks (the paper's "blob" support).
format_version: 1
generator: upholstered_block
category: sofa
expected: chair
count: 10
notes: blob support, rounded blocks
params:
  width: {uniform: [0.75, 1.60]}
  depth: {uniform: [0.75, 0.95]}
  seat_height: {uniform: [0.38, 0.46]}
  back_height: {uniform: [0.30, 0.45]}
  back_thickness: {uniform: [0.15, 0.25]}
  arm_height: {choice: [0, 0.18, 0.22]}
  arm_width: {uniform: [0.10, 0.18]}
  roundness: {uniform: [0.2, 0.45]}
view:
  azimuth: {uniform: [-150, -30]}
  elevation: {uniform: [15, 40]}
