# Rule: class names are unique across files (see a_stool.yaml).
format_version: 1
class: stool
prior: 0.2
parts:
  seat: {recognizer: placeable}
