# Rule: malformed YAML gives a clear error.
format_version: 1
class: unclosed_bracket
prior: 0.1
parts:
  seat: {recognizer: placeable
relations: []
