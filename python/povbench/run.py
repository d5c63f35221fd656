"""Loading and running suites from Python, as `povbench run` does."""

import importlib
import json
import os
import sys

from . import _povbench
from .report import Report


def _as_list(value):
    if value is None:
        return []
    if isinstance(value, (str, os.PathLike)) or isinstance(value, type):
        return [value]
    return list(value)


def _import_class(spec):
    module, _, name = spec.partition(":")
    target = importlib.import_module(module)
    for part in name.split("."):
        target = getattr(target, part)
    return target


def _suite_classes(files, given):
    """The classes of the suites' {"python": "module:Class"} entries that
    `given` lacks (files that do not parse are left to the suite reader)."""
    known = {f"{c.__module__}:{c.__qualname__}" for c in given}
    found = []
    for f in files:
        try:
            with open(f) as stream:
                entries = json.load(stream).get("planners", [])
        except (OSError, ValueError, AttributeError):
            continue
        for entry in entries if isinstance(entries, list) else []:
            spec = entry.get("python") if isinstance(entry, dict) else None
            if isinstance(spec, str) and spec not in known:
                known.add(spec)
                try:
                    found.append(_import_class(spec))
                except (ImportError, AttributeError, ValueError):
                    pass  # The suite reader says it is not loaded.
    return found


def load_suite(files, python=None, plugins=None):
    """Suites or scenario files as one suite, checked as the CLI checks them
    (InputError naming the file, the place and the problem). `python`: the
    Python planner classes the suite may name (besides those its
    {"python": "module:Class"} entries name, imported here); `plugins`:
    plugin libraries.
    """
    files = [str(f) for f in _as_list(files)]
    python = _as_list(python)
    return _povbench._load_suite(files, python + _suite_classes(files, python),
                                 [str(p) for p in _as_list(plugins)])


def planners(python=None, plugins=None):
    """Every planner the registry knows (as `povbench planners --json`)."""
    return _povbench._planners(_as_list(python),
                               [str(p) for p in _as_list(plugins)])


class RunResult(Report):
    """The report of a run, and what the run did."""

    def __init__(self, raw, path):
        super().__init__(raw["report"], path)
        self.ran = raw["ran"]
        self.skipped = raw["skipped"]
        self.planned = raw["planned"]
        self.interrupted = raw["interrupted"]
        self.wall_s = raw["wall_s"]
        self.simulated_s = raw["simulated_s"]


def run(files, out="reports/latest.json", jobs=None, planners=None,
        pairs=None, repeats=None, seed=None, perturbation_seed=None,
        segmentation=None, odometry=None, shard=None, resume=False,
        trajectories=False, python=None, plugins=None, progress=None):
    """Runs suites or scenarios (a suite object from load_suite too) with
    the CLI's options: `povbench run FILES --out OUT --jobs N --planners
    a,b --pairs N --repeats K --seed S --perturbation-seed P --segmentation
    SPEC --shard i/N --resume --trajectories`; `shard` is (i, N);
    `odometry` a suite's "odometry" object; `progress(dict)` is called
    after each episode. Ctrl-C stops the run, leaves the report of what
    finished at `out` (resume=True runs the rest) and raises
    KeyboardInterrupt.
    """
    suite = files if isinstance(files, _povbench.Suite) else load_suite(
        files, python, plugins)
    options = {
        "out": str(out), "jobs": jobs, "pairs": pairs, "repeats": repeats,
        "seed": seed, "perturbation_seed": perturbation_seed,
        "segmentation": segmentation, "odometry": odometry,
        "shard": tuple(shard) if shard is not None else None,
        "resume": resume, "trajectories": trajectories, "progress": progress,
        "planners": list(planners) if planners is not None else None,
        "command": "python: " + " ".join(sys.argv),
    }
    return RunResult(_povbench._run(suite, options), str(out))


def run_episode(files, planner, pair=0, scenario="", repeat=0, python=None,
                plugins=None):
    """One episode of variant `planner` on pair `pair` (trial `repeat`) of
    `scenario` (a name; default the first), exactly as a run of the suite
    would run it, without writing a report. Returns the episode as a dict
    (docs/formats.md, episodes)."""
    suite = files if isinstance(files, _povbench.Suite) else load_suite(
        files, python, plugins)
    return _povbench._run_episode(suite, scenario, pair, planner, repeat)
