# Rule: a part may only allow design patterns its recognizer's pattern set defines.
format_version: 1
class: unknown_pattern
prior: 0.1
parts:
  support_to_ground:
    recognizer: support_to_ground
    design_patterns: [four_legs, ten_legs]
