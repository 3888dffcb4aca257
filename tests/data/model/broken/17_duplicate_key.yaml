# Rule: a key given twice in one mapping is an error (YAML would silently keep one).
format_version: 1
class: duplicate_key
prior: 0.1
parts:
  seat:
    recognizer: placeable
    recognizer: support_to_ground
