# Rule: malformed YAML gives a clear error: a '[' closed by '}'.
format_version: 1
class: mismatched_bracket
prior: 0.1
parts:
  seat: {recognizer: placeable, design_patterns: [single_plate}
