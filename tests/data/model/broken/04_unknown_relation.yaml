# Rule: a relation must name a known relation.
format_version: 1
class: unknown_relation
prior: 0.1
parts:
  seat: {recognizer: placeable}
  support_to_ground: {recognizer: support_to_ground}
relations:
  - {relation: glued_to, parts: [seat, support_to_ground]}
