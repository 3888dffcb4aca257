# Rule: numbers must be finite; a quoted number is text.
format_version: 1
class: number_out_of_range
prior: 1e999
parts:
  seat: {recognizer: placeable, p_given_not_class: "0.3"}
