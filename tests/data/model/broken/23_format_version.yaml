# Rule: this fclass reads format_version 1 only.
format_version: 2
class: format_version
prior: 0.1
parts:
  seat: {recognizer: placeable}
