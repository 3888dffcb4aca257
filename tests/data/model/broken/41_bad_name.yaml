# Rule: class, part and pattern names are lower-case identifiers.
format_version: 1
class: Bad Name
prior: 0.1
parts:
  Seat: {recognizer: placeable}
