# Rule: YAML indents with spaces, not tabs.
format_version: 1
class: tabs
prior: 0.1
parts:
	seat: {recognizer: placeable}
