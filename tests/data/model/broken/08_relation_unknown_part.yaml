# Rule: relations may only name parts the class has.
format_version: 1
class: relation_unknown_part
prior: 0.1
parts:
  seat: {recognizer: placeable}
relations:
  - {relation: perpendicular, parts: [seat, back_support]}
