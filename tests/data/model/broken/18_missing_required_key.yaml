# Rule: required keys must be present (a class needs prior and parts).
format_version: 1
class: missing_required_key
description: a class without parts
