# yaml-language-server: $schema=../schemas/class.schema.json
# A plate seen by its rim (plate.yaml's plate): a plate's well lies 3-8 mm above the
# table or floor under it (its foot ring's height, catalogue plates), within the depth
# noise there, so that the support plane takes the well and the scan keeps the rim, a
# low ring round it. The surface is the disc the rim bounds. One description of its own:
# the rim is a rare way to see a surface in general (design_patterns/placeable.yaml), and
# plate.yaml's one part would carry that rarity as its grade.
format_version: 1
class: plate
variant: rim
description: a plate whose well the support plane took, seen by its rim
primary_function: holding food
prior: 0.05
parts:
  surface:
    recognizer: placeable
    p_given_not_class: 0.2
    design_patterns: [rim_ring]
    params:
      # plate.yaml's ranges (side plates 15-20 cm across, dinner plates 25-28 cm, platters
      # to 40 cm), measured on the disc the rim bounds.
      area: {trapezoid: [0.01, 0.025, 0.12, 0.2], units: m2}
      length: {trapezoid: [0.12, 0.16, 0.35, 0.45], units: m}
      # The rim's mean height: a plate is 2-3 cm tall at its rim.
      height_above_ground: {trapezoid: [0.0, 0.005, 0.04, 0.06], units: m}
      tilt: {gaussian: {mean: 0, sigma: 10}, units: deg}
      clearance_above: {value: 5, units: cm}
whole_object_tests:
  - {test: clear_above, parts: [surface], params: {height: {value: 5, units: cm}}}
  - {test: explains_object, parts: [surface], params: {min_fraction: 0.6}}
