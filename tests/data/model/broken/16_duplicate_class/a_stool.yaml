# Rule: class names are unique across files (see b_stool.yaml).
format_version: 1
class: stool
prior: 0.1
parts:
  seat: {recognizer: placeable}
