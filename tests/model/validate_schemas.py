#!/usr/bin/python3
"""Validates the bundled YAML against the generated JSON Schemas with a real validator.

Usage: validate_schemas.py SOURCE_DIR

Every classes.d/*.yaml must be valid under schemas/class.schema.json and every
design_patterns/*.yaml under schemas/design_pattern.schema.json (Draft 7, checked with
python3-jsonschema and python3-yaml from Debian). So that the schemas are not vacuous,
a few files of the broken corpus must be rejected, each at the expected place.
Exits 0 when all holds, 1 otherwise, printing one line per failure.
"""
import json
import pathlib
import sys

import jsonschema
import yaml

BROKEN = "tests/data/model/broken"

# (file under BROKEN, schema, JSON path of an expected error, text in its message)
MUST_FAIL = [
    ("01_unknown_key.yaml", "class", "", "'colour' was unexpected"),
    ("01_unknown_key.yaml", "class", "parts.seat", "'optinal' was unexpected"),
    ("03_unknown_recognizer.yaml", "class", "parts.seat.recognizer", "'sittable' is not one of"),
    ("04_unknown_relation.yaml", "class", "relations.0.relation", "'glued_to' is not one of"),
    ("07_undeclared_parameter.yaml", "class", "parts.seat.params", "'colour' was unexpected"),
    ("09_unit_mismatch.yaml", "class", "parts.seat.params.height_above_ground", ""),
    ("10_sigma_not_positive.yaml", "class", "parts.seat.params.tilt.gaussian.sigma",
     "0 is less than or equal to the minimum of 0"),
    ("13_prior_out_of_range.yaml", "class", "prior", "1.5 is greater than the maximum of 1"),
    ("18_missing_required_key.yaml", "class", "", "'prior' is a required property"),
    ("21_unknown_unit.yaml", "class", "parts.seat.params.height_above_ground", ""),
    ("23_format_version.yaml", "class", "format_version", "1 was expected"),
    ("14_pattern_prior_out_of_range.yaml", "design_pattern", "patterns.two_sided.prior",
     "1.3 is greater than the maximum of 1"),
    ("30_unknown_generic_part.yaml", "design_pattern", "generic_part", "'armrest' is not one of"),
    ("32_integer_out_of_range.yaml", "design_pattern", "patterns.many_legs.params.count",
     "20 is greater than the maximum of 12"),
    ("33_string_not_a_choice.yaml", "design_pattern", "patterns.side_by_side_planks.params.members",
     "'planks' is not one of"),
]


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def all_errors(validator, document):
    """Every error, descending into oneOf/anyOf/allOf/if-then branches."""
    out = []
    stack = list(validator.iter_errors(document))
    while stack:
        e = stack.pop()
        out.append(e)
        stack.extend(e.context)
    return out


def json_path(error):
    return ".".join(str(p) for p in error.absolute_path)


def main():
    root = pathlib.Path(sys.argv[1])
    validators = {}
    for kind in ("class", "design_pattern"):
        schema = json.loads((root / "schemas" / f"{kind}.schema.json").read_text())
        jsonschema.Draft7Validator.check_schema(schema)
        validators[kind] = jsonschema.Draft7Validator(schema)

    failures = []
    checked = 0
    for folder, kind in (("classes.d", "class"), ("design_patterns", "design_pattern")):
        for path in sorted((root / folder).glob("*.yaml")):
            checked += 1
            for e in validators[kind].iter_errors(load(path)):
                failures.append(f"{folder}/{path.name}: {json_path(e)}: {e.message}")

    for name, kind, where, text in MUST_FAIL:
        errors = all_errors(validators[kind], load(root / BROKEN / name))
        if not any(json_path(e) == where and text in e.message for e in errors):
            failures.append(f"{BROKEN}/{name}: the {kind} schema does not reject it at "
                            f"'{where}' with '{text}'; its errors: "
                            + "; ".join(f"{json_path(e)}: {e.message}" for e in errors))

    for line in failures:
        print(line)
    if not failures:
        print(f"validate_schemas: {checked} bundled files valid, "
              f"{len(MUST_FAIL)} broken files rejected")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
