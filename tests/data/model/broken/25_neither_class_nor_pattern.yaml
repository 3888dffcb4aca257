# Rule: a model file is a class file (class:) or a design-pattern file (generic_part:).
format_version: 1
name: chair
prior: 0.1
