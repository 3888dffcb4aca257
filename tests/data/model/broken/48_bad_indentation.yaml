# Rule: malformed YAML gives a clear error: entries of one block line up.
format_version: 1
class: bad_indentation
prior: 0.1
parts:
  seat:
    recognizer: placeable
   optional: true
