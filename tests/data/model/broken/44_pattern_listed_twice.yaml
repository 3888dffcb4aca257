# Rule: a part lists each allowed design pattern once.
format_version: 1
class: pattern_listed_twice
prior: 0.1
parts:
  support_to_ground:
    recognizer: support_to_ground
    design_patterns: [four_legs, blob, four_legs]
