# Rule: the priors of the patterns of one generic part sum to 1 (within 1e-6).
format_version: 1
generic_part: handle
patterns:
  two_sided: {realization: two_sided, prior: 0.7}
  one_sided: {realization: one_sided, prior: 0.2}
