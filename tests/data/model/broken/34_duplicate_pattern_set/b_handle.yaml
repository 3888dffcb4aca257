# Rule: one design-pattern set per generic part (see a_handle.yaml).
format_version: 1
generic_part: handle
patterns:
  one_sided: {realization: one_sided, prior: 1.0}
