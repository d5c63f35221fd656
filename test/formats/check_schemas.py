#!/usr/bin/python3
"""Validates povbench's committed files against the JSON Schemas in docs/schemas/.

Usage: /usr/bin/python3 test/formats/check_schemas.py [REPO_ROOT]

REPO_ROOT defaults to two levels above this script. Checked:
  scenarios        scenarios/*.json, scenarios/studies/*.json, scenarios/barn/world_*.json
  suites           scenarios/suites/*.json, scenarios/barn/barn-*.json (import-barn's)
  reports          reports/*.json, reports/ablations/*.json, test/**/data/*report*.json,
                   each with the scenario documents its context.suite echoes
  gate rules       reports/gate-rules.json
  documentation    every ```json block of docs/formats.md that carries a "schema"
  self-check       in-memory documents the schemas must reject (and the valid
                   documents they are made from, which they must accept)

Prints one line per failure (file, JSON path, what failed), then a line
"N passed, M failed"; exits 1 when anything failed, 2 when it cannot run.
Needs Debian's python3-jsonschema (apt-get install python3-jsonschema).
"""
import copy
import glob
import json
import os
import re
import sys

try:
    import jsonschema
except ImportError:
    print("check_schemas.py: python3-jsonschema is missing "
          "(apt-get install python3-jsonschema)", file=sys.stderr)
    sys.exit(2)

SCHEMA_FILES = {
    "scenario": "scenario.schema.json",
    "suite": "suite.schema.json",
    "report": "report.schema.json",
    "gate-rules": "gate-rules.schema.json",
}
KIND_OF_SCHEMA_ID = {
    "povbench.scenario/1": "scenario",
    "povbench.suite/1": "suite",
    "povbench.report/1": "report",
}


def json_path(parts):
    """A path like obstacles[3].radius, as povbench's own messages name it."""
    out = ""
    for p in parts:
        if isinstance(p, int):
            out += "[%d]" % p
        else:
            out += ("." if out else "") + str(p)
    return out or "(top level)"


def short(text, limit=240):
    return text if len(text) <= limit else text[:limit - 3] + "..."


def describe(error):
    """The most specific message of an error (anyOf/oneOf: its best branch)."""
    if error.context:
        best = jsonschema.exceptions.best_match(error.context)
        if best is not None:
            return describe(best)
    return error


class Checker:
    def __init__(self, root):
        self.root = root
        self.passed = 0
        self.failed = 0
        self.validators = {}
        for kind, name in SCHEMA_FILES.items():
            path = os.path.join(root, "docs", "schemas", name)
            with open(path, encoding="utf-8") as f:
                schema = json.load(f)
            jsonschema.Draft7Validator.check_schema(schema)
            self.validators[kind] = jsonschema.Draft7Validator(schema)

    def rel(self, path):
        return os.path.relpath(path, self.root)

    def errors(self, kind, document, prefix=()):
        """(path, message) of every violation of the `kind` schema."""
        out = []
        for error in self.validators[kind].iter_errors(document):
            leaf = describe(error)
            out.append((json_path(list(prefix) + list(leaf.absolute_path)),
                        short(leaf.message)))
        return sorted(out)

    def report(self, name, problems):
        for where, what in problems:
            print("%s: %s: %s" % (name, where, what))
        if problems:
            self.failed += 1
        else:
            self.passed += 1

    def load(self, path):
        try:
            with open(path, encoding="utf-8") as f:
                return json.load(f), None
        except (OSError, ValueError) as e:
            return None, ("(file)", "cannot read as JSON: %s" % e)

    def check_file(self, kind, path):
        document, problem = self.load(path)
        if problem:
            self.report(self.rel(path), [problem])
            return
        problems = self.errors(kind, document)
        if kind == "report":
            problems += self.echoed_scenarios(document)
        self.report(self.rel(path), problems)

    def echoed_scenarios(self, report):
        """The scenario documents a report's context.suite echoes."""
        try:
            echoed = report["context"]["suite"]["scenarios"]
        except (KeyError, TypeError):
            return []
        problems = []
        for i, s in enumerate(echoed if isinstance(echoed, list) else []):
            if isinstance(s, dict) and isinstance(s.get("document"), dict):
                prefix = ("context", "suite", "scenarios", i, "document")
                problems += self.errors("scenario", s["document"], prefix)
        return problems

    def check_docs(self, path):
        """Every ```json block of a Markdown file that names a schema."""
        if not os.path.exists(path):
            return
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for match in re.finditer(r"^```json\n(.*?)^```", text, re.M | re.S):
            line = text.count("\n", 0, match.start()) + 1
            try:
                document = json.loads(match.group(1))
            except ValueError:
                continue  # A fragment, not a document.
            kind = (KIND_OF_SCHEMA_ID.get(document.get("schema"))
                    if isinstance(document, dict) else None)
            if kind:
                self.report("%s:%d" % (self.rel(path), line),
                            self.errors(kind, document))

    def must_reject(self, name, kind, document):
        if self.errors(kind, document):
            self.passed += 1
        else:
            print("self-check: %s: accepted, but the %s schema must reject it"
                  % (name, kind))
            self.failed += 1

    def must_accept(self, name, kind, document):
        self.report("self-check: " + name, self.errors(kind, document))


def self_check(c):
    """Proves the schemas can fail: broken documents must be rejected."""
    scenario = {
        "schema": "povbench.scenario/1",
        "name": "tiny",
        "arena": {"size": [10, 10]},
        "obstacles": [{"shape": "circle", "center": [5, 5], "radius": 0.5,
                       "height": 1, "class": "tree"}],
        "generate": [{"kind": "poisson_disk", "seed": 1, "region": [[1, 1], [9, 9]],
                      "min_gap": 2, "radius": [0.2, 0.4], "height": 2,
                      "class": "rock"}],
        "pairs": [{"start": [1, 1, 0], "goal": [9, 9]}],
    }
    suite = {
        "schema": "povbench.suite/1",
        "name": "tiny",
        "scenarios": ["../env1.json"],
        "planners": [{"name": "povnav", "type": "povnav", "params": {},
                      "sweep": {"w1": [0.5, 1]}}],
        "segmentation": {"model": "noisy", "flip": 0.01},
    }
    report = {
        "schema": "povbench.report/1",
        "episodes": [{"scenario": "tiny", "pair": 0, "planner": "povnav",
                      "outcome": "success", "min_clearance_m": None,
                      "a_key_from_the_future": 1}],
    }
    c.must_accept("minimal scenario", "scenario", scenario)
    c.must_accept("minimal suite", "suite", suite)
    c.must_accept("minimal report", "report", report)

    def changed(document, edit):
        d = copy.deepcopy(document)
        edit(d)
        return d

    cases = [
        ("unknown scenario key", "scenario",
         changed(scenario, lambda d: d.update(obstacle=[]))),
        ("obstacle of a wrong shape", "scenario",
         changed(scenario, lambda d: d["obstacles"][0].update(shape="triangle"))),
        ("circle without radius", "scenario",
         changed(scenario, lambda d: d["obstacles"][0].pop("radius"))),
        ("empty class name", "scenario",
         changed(scenario, lambda d: d["obstacles"][0].update({"class": ""}))),
        ("declared class with a bad colour", "scenario",
         changed(scenario, lambda d: d.update(classes=[{"name": "pillar", "colour": [0, 300, 0]}]))),
        ("sky navigable", "scenario",
         changed(scenario, lambda d: d.update(navigable=["sky"]))),
        ("generator without a class", "scenario",
         changed(scenario, lambda d: d["generate"][0].pop("class"))),
        ("attempts out of range", "scenario",
         changed(scenario, lambda d: d["generate"][0].update(attempts=0))),
        ("suite without planners", "suite",
         changed(suite, lambda d: d.pop("planners"))),
        ("unknown planner key", "suite",
         changed(suite, lambda d: d["planners"][0].update(parameters={}))),
        ("noise under the perfect model", "suite",
         changed(suite, lambda d: d["segmentation"].update(model="perfect"))),
        ("report episode without outcome", "report",
         changed(report, lambda d: d["episodes"][0].pop("outcome"))),
        ("report episode of an unknown outcome", "report",
         changed(report, lambda d: d["episodes"][0].update(outcome="won"))),
        ("report of another schema", "report",
         changed(report, lambda d: d.update(schema="povbench.report/2"))),
    ]
    for name, kind, document in cases:
        c.must_reject(name, kind, document)


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.abspath(argv[1] if len(argv) > 1
                           else os.path.join(here, os.pardir, os.pardir))
    try:
        c = Checker(root)
    except (OSError, ValueError, jsonschema.exceptions.SchemaError) as e:
        print("check_schemas.py: cannot load the schemas: %s" % e, file=sys.stderr)
        return 2

    def files(*patterns):
        out = []
        for p in patterns:
            out += glob.glob(os.path.join(root, p), recursive=True)
        return sorted(set(out))

    for path in files("scenarios/*.json", "scenarios/studies/*.json",
                      "scenarios/barn/world_*.json",
                      "test/python/data/small.json"):
        c.check_file("scenario", path)
    for path in files("scenarios/suites/*.json", "scenarios/barn/barn-*.json",
                      "test/python/data/suite.json"):
        c.check_file("suite", path)
    for path in files("reports/*.json", "reports/ablations/*.json",
                      "test/**/data/*report*.json"):
        if os.path.basename(path) == "gate-rules.json":
            c.check_file("gate-rules", path)
        else:
            c.check_file("report", path)
    c.check_docs(os.path.join(root, "docs", "formats.md"))
    self_check(c)

    print("%d passed, %d failed" % (c.passed, c.failed))
    return 1 if c.failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
