# Rule: a whole-object test with required roles needs the parts it is applied to.
format_version: 1
class: test_without_parts
prior: 0.1
parts:
  seat: {recognizer: placeable}
whole_object_tests:
  - {test: room_for_sitter}
  - {test: room_for_sitter, parts: [seat, legs]}
