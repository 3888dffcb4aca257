# Rule: a design pattern's prior is a probability within [0, 1].
format_version: 1
generic_part: handle
patterns:
  two_sided: {realization: two_sided, prior: 1.3}
  one_sided: {realization: one_sided, prior: -0.3}
