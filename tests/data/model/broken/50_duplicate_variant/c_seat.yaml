# The main description of class seat: valid beside its variant (see a_seat.yaml).
format_version: 1
class: seat
prior: 0.1
parts:
  seat: {recognizer: placeable}
