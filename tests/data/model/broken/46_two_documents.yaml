# Rule: a model file holds exactly one YAML document.
format_version: 1
class: two_documents
prior: 0.1
parts:
  seat: {recognizer: placeable}
---
class: second_document
