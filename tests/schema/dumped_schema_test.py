#!/usr/bin/env python3
"""The editor case schema (`quicksand schema --dump DIR`, DIR/case.schema.json) checked with an
independent validator, Debian's python3-jsonschema: it is a valid draft-07 schema, every shipped
case (docs/examples and the case files of docs/studies) passes it, and deliberately broken cases
(a wrong model parameter, a wrong type name, an unknown key of a model) fail it, so the schema
really constrains each model's parameters.

Usage: dumped_schema_test.py QUICKSAND SOURCE_DIR WORK_DIR
"""
import copy
import glob
import json
import os
import subprocess
import sys
import unittest

try:
    import jsonschema
except ImportError:  # never skipped silently: CI installs it (scripts/test.sh)
    sys.exit("dumped_schema_test.py needs the Debian package python3-jsonschema "
             "(apt-get install python3-jsonschema; scripts/test.sh installs it)")

CLI, SOURCE_DIR, WORK_DIR = sys.argv[1:4]


def dump_schema():
    folder = os.path.join(WORK_DIR, "schemas")
    subprocess.run([CLI, "schema", "--dump", folder], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "case.schema.json")) as f:
        return json.load(f)


def shipped_cases():
    """Every case file shipped under docs/: a JSON object with a "run" (study files have "stages")."""
    files = sorted(glob.glob(os.path.join(SOURCE_DIR, "docs", "examples", "**", "*.json"), recursive=True))
    files += sorted(glob.glob(os.path.join(SOURCE_DIR, "docs", "studies", "*", "*.json")))
    cases = {}
    for path in files:
        with open(path) as f:
            doc = json.load(f)
        if isinstance(doc, dict) and "run" in doc and "stages" not in doc:
            cases[os.path.relpath(path, SOURCE_DIR)] = doc
    return cases


SCHEMA = dump_schema()
VALIDATOR = jsonschema.Draft7Validator(SCHEMA)
CASES = shipped_cases()


def problems(doc):
    return ["/" + "/".join(str(p) for p in e.absolute_path) + ": " + e.message
            for e in VALIDATOR.iter_errors(doc)]


def a_case_with(family_key):
    """A shipped case that has the family slot `family_key` (a deep copy)."""
    for doc in CASES.values():
        if family_key in doc:
            return copy.deepcopy(doc)
    raise AssertionError(f"no shipped case sets /{family_key}")


class DumpedSchema(unittest.TestCase):
    def test_is_a_valid_draft_07_schema(self):
        self.assertEqual(SCHEMA["$schema"], "http://json-schema.org/draft-07/schema#")
        jsonschema.Draft7Validator.check_schema(SCHEMA)

    def test_editor_option_prints_the_dumped_schema(self):
        printed = subprocess.run([CLI, "schema", "--editor"], check=True, capture_output=True, text=True).stdout
        self.assertEqual(json.loads(printed), SCHEMA)

    def test_every_model_slot_is_a_choice_on_its_type(self):
        for family in ("contact", "drag", "fluid", "coupling", "controller", "probe", "writer", "source"):
            choice = SCHEMA["definitions"][family + "_choice"]
            self.assertIn("enum", choice["properties"]["type"], family)
            self.assertTrue(choice["allOf"], family)
            for case in choice["allOf"]:
                name = case["if"]["properties"]["type"]["const"]
                self.assertEqual(case["then"], {"$ref": f"#/definitions/{family}.{name}"})
        self.assertIn("youngs_modulus", json.dumps(SCHEMA["definitions"]["material"]))
        self.assertIn("damping", SCHEMA["definitions"]["contact.hertz_mindlin"]["properties"])

    def test_every_shipped_case_passes(self):
        self.assertGreaterEqual(len(CASES), 10, sorted(CASES))
        for name, doc in CASES.items():
            with self.subTest(case=name):
                self.assertEqual(problems(doc), [])

    def test_a_wrong_model_parameter_fails(self):
        doc = a_case_with("contact")
        doc["contact"] = {"type": "hertz_mindlin", "damping": "viscous"}
        found = problems(doc)
        self.assertTrue(any(p.startswith("/contact/damping") for p in found), found)

    def test_a_wrong_type_name_fails(self):
        doc = a_case_with("sources")
        doc["sources"][0]["type"] = "latice"
        found = problems(doc)
        self.assertTrue(any(p.startswith("/sources/0/type") for p in found), found)

    def test_an_unknown_parameter_of_a_model_fails(self):
        doc = a_case_with("controllers")
        doc["controllers"][0]["not_a_parameter"] = 1
        found = problems(doc)
        self.assertTrue(any("not_a_parameter" in p for p in found), found)

    def test_a_parameter_out_of_range_fails(self):
        doc = a_case_with("fluid")
        doc["fluid"]["viscosity"] = -1.0
        found = problems(doc)
        self.assertTrue(any(p.startswith("/fluid/viscosity") for p in found), found)

if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
