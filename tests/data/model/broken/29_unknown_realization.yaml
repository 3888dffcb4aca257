# Rule: a design pattern names one of its recognizer's realizations.
format_version: 1
generic_part: support_to_ground
patterns:
  legs: {realization: legs, prior: 0.5}
  tripod: {realization: tripod, prior: 0.5}
