# Rule: a class's variants are unique (see b_seat.yaml); the main description and a
# variant may share the class name (see c_seat.yaml).
format_version: 1
class: seat
variant: long
prior: 0.1
parts:
  seat: {recognizer: placeable}
