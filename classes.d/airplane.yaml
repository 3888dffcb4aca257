# yaml-language-server: $schema=../schemas/class.schema.json
# An airplane (model) (paper 4.3.2, fig. 12): a central axis (the fuselage, a deformed
# stick), an off-ground support (two wings sharing a normal), a vertical stabilizer
# perpendicular to the wings, an optional horizontal stabilizer; every part is
# connected to the fuselage. The paper's tolerance of 1% around pi/2 is for Cyberware
# scans; Kinect-like noise needs 10%.
format_version: 1
class: airplane
primary_function: flying
prior: 0.05
parts:
  fuselage:
    recognizer: central_axis
    p_given_not_class: 0.4
    params:
      length: {trapezoid: [0.08, 0.15, 1.5, 2.5], units: m}
      tilt: {trapezoid: [50, 70, 90, 91], units: deg}
      max_deformation: 0.25
  wings:
    recognizer: off_ground_support
    p_given_not_class: 0.1
    params:
      max_size_ratio: 1.6
      max_normal_angle: {value: 20, units: deg}
      # Wings are level: a dihedral of 0-10 deg on each side keeps their mean normal up;
      # a model resting on a wingtip or on one wheel of its gear tilts 25 deg at most.
      wing_tilt: {trapezoid: [-1, 0, 30, 50], units: deg}
  vertical_stabilizer:
    recognizer: stabilizer
    design_patterns: [vertical_fin]
    p_given_not_class: 0.3
  horizontal_stabilizer:
    recognizer: stabilizer
    optional: true
    design_patterns: [horizontal_pair]
    p_given_not_class: 0.3
relations:
  - {relation: normals_perpendicular, parts: [wings, vertical_stabilizer],
     params: {relative_tolerance: 0.1}, p_given_class: 0.95, p_given_not_class: 0.2}
  - {relation: similar_size, parts: [wings, horizontal_stabilizer], params: {max_ratio: 20},
     p_given_class: 0.9, p_given_not_class: 0.5}
cues:
  - {from: fuselage, give: attachment, to: [wings, vertical_stabilizer, horizontal_stabilizer]}
  - {from: wings, give: wing_normal, to: [vertical_stabilizer, horizontal_stabilizer]}
# An airplane is its fuselage, wings and tail: what else the segmentation leaves beside
# them (engines, landing gear, a propeller's disc, specks of the wing roots) holds well
# under half of its points.
whole_object_tests:
  - {test: all_connected_to, parts: [fuselage]}
  - {test: explains_object, parts: [fuselage], params: {min_fraction: 0.5}}
