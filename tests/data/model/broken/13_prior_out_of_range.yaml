# Rule: priors and likelihoods are probabilities within [0, 1].
format_version: 1
class: prior_out_of_range
prior: 1.5
parts:
  seat: {recognizer: placeable, p_given_not_class: -0.2}
