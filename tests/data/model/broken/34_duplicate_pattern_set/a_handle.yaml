# Rule: one design-pattern set per generic part (see b_handle.yaml).
format_version: 1
generic_part: handle
patterns:
  two_sided: {realization: two_sided, prior: 1.0}
