# Rule: parameters a recognizer does not declare are errors.
format_version: 1
class: undeclared_parameter
prior: 0.1
parts:
  seat:
    recognizer: placeable
    params:
      colour: {value: 3, units: m}
