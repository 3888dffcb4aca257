# yaml-language-server: $schema=../schemas/class.schema.json
# A glass: a container with an open top to drink from, nothing to grasp it by.
format_version: 1
class: glass
primary_function: drinking from a held container
prior: 0.1
parts:
  container:
    recognizer: container
    # one drinks from an open vessel: a closed body is no container of a drink
    design_patterns: [cylinder, convex_concave_pair]
    p_given_not_class: 0.3
    params:
      height: {trapezoid: [0.05, 0.07, 0.22, 0.28], units: m}
      diameter: {trapezoid: [0.035, 0.05, 0.1, 0.13], units: m}
      capacity: {trapezoid: [50, 100, 600, 900], units: ml}
      aperture_tilt: {gaussian: {mean: 0, sigma: 15}, units: deg}
# A glass is its container: a handle, 10-20 % of a mug's surface (a 1.5 cm strap looped
# 10 cm round, beside a body 8 cm across and 9 cm high), is something to grasp it by;
# what else segmentation leaves beside a glass's container (specks of rim, a stem's
# foot) stays under 10 % of its points (at most 8 % on the 26 glasses the dev sets
# accept; a blocked mug's handle leaves 9-14 %).
whole_object_tests:
  - {test: explains_object, parts: [container], params: {min_fraction: 0.9}}
