# Rule: a design-pattern file is for a known recognizer with realizations.
format_version: 1
generic_part: armrest
patterns:
  single_plate: {realization: single_plate, prior: 1.0}
