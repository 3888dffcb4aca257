# Rule: a cue may only go to parts whose recognizers read it.
format_version: 1
class: cue_not_read
prior: 0.1
parts:
  seat: {recognizer: placeable}
  support_to_ground: {recognizer: support_to_ground}
cues:
  - {from: seat, give: attachment, to: [support_to_ground]}
