# Rule: a part must name a known recognizer.
format_version: 1
class: unknown_recognizer
prior: 0.1
parts:
  seat:
    recognizer: sittable
