# Rule: a class's variants are unique (see a_seat.yaml).
format_version: 1
class: seat
variant: long
prior: 0.2
parts:
  seat: {recognizer: placeable}
