# Rule: unknown keys are errors (here a misspelt top-level key and a key of a part).
format_version: 1
class: unknown_key
prior: 0.1
colour: red
parts:
  seat:
    recognizer: placeable
    optinal: true
