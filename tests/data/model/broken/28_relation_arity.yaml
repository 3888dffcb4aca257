# Rule: a relation takes as many parts as it has roles.
format_version: 1
class: relation_arity
prior: 0.1
parts:
  seat: {recognizer: placeable}
  support_to_ground: {recognizer: support_to_ground}
relations:
  - {relation: perpendicular, parts: [seat]}
  - {relation: supports_stably, parts: [support_to_ground, seat, seat]}
