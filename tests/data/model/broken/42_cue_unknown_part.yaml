# Rule: cues flow between parts the class has.
format_version: 1
class: cue_unknown_part
prior: 0.1
parts:
  seat: {recognizer: placeable}
cues:
  - {from: armrest, give: attachment, to: [seat]}
  - {from: seat, give: supported_surface, to: [legs]}
