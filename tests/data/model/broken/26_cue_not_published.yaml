# Rule: a cue must be one the source part's recognizer publishes.
format_version: 1
class: cue_not_published
prior: 0.1
parts:
  seat: {recognizer: placeable}
  support_to_ground: {recognizer: support_to_ground}
cues:
  - {from: seat, give: wing_normal, to: [support_to_ground]}
