# Rule: values of the wrong type are errors.
format_version: 1
class: wrong_type
prior: high
parts:
  seat:
    recognizer: placeable
    optional: maybe
relations: {relation: connected}
