# yaml-language-server: $schema=../schemas/class.schema.json
# A plate: a shallow, slightly dished surface lying on the table that food is put on.
format_version: 1
class: plate
primary_function: holding food
prior: 0.05
parts:
  surface:
    recognizer: placeable
    p_given_not_class: 0.2
    design_patterns: [single_plate, side_by_side_plates, side_by_side_sticks]
    params:
      area: {trapezoid: [0.01, 0.025, 0.12, 0.2], units: m2}
      length: {trapezoid: [0.12, 0.16, 0.35, 0.45], units: m}
      height_above_ground: {trapezoid: [0.0, 0.005, 0.04, 0.06], units: m}
      tilt: {gaussian: {mean: 0, sigma: 10}, units: deg}
      max_deformation: 0.3
      # Dinner and side plates are round, platters oval up to about 1.6:1: a strip (a
      # toy wing, a slat) is no dish.
      max_length_to_width: 1.6
      clearance_above: {value: 5, units: cm}
whole_object_tests:
  - {test: clear_above, parts: [surface], params: {height: {value: 5, units: cm}}}
  # A plate is its surface (and maybe a rim): the wing of a toy airplane is not one.
  - {test: explains_object, parts: [surface], params: {min_fraction: 0.6}}
