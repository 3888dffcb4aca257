# Rule: a whole-object test must name a known test.
format_version: 1
class: unknown_test
prior: 0.1
parts:
  seat: {recognizer: placeable}
whole_object_tests:
  - {test: room_for_sleeper, parts: [seat]}
