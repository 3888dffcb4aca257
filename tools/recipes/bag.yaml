# A bag: a rounded box body with one or two loop handles.
format_version: 1
generator: strap_box
category: bag
expected: bag
count: 10
params:
  width: {uniform: [0.28, 0.42]}
  depth: {uniform: [0.10, 0.18]}
  height: {uniform: [0.22, 0.32]}
  roundness: {uniform: [0.15, 0.35]}
  handle_count: {choice: [1, 2]}
  handle_height: {uniform: [0.08, 0.15]}
  handle_span: {uniform: [0.10, 0.18]}
  handle_radius: {uniform: [0.006, 0.01]}
view:
  azimuth: {uniform: [-130, -50]}
  elevation: {uniform: [20, 40]}
