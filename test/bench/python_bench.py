"""Timings of the Python module (docs/python.md, Measurements): not a test
(nothing is asserted), run by hand after scripts/build:

    PYTHONPATH=build/python:examples/python /usr/bin/python3 \\
        test/bench/python_bench.py [--repeats 5] [--quick]

prints, each as the minimum and median of --repeats runs (the machine may
be shared: the minimum is the least disturbed): the time one Python planner
call costs the harness above the planner's own work, Env.step at the
scenario's 640 x 480, the wall time of a Python planner's run at 1 and 2
jobs, and VectorEnv steps per second at n = 1, 2, 8, 32 (mask only)."""

import argparse
import os
import statistics
import tempfile
import time

import numpy as np

import goal_seeker
import povbench

ENV1 = "scenarios/env1.json"


class Idle(povbench.Planner):
    """No work of its own: what the harness measures is the call's cost."""
    name = "py-idle"

    def act(self, obs):
        return (0.0, 0.0)


class Touch(Idle):
    """Reads the mask view's shape: the call plus one numpy view."""
    name = "py-touch"

    def act(self, obs):
        obs.mask.shape
        return (0.0, 0.0)


def spread(values):
    return f"min {min(values):.4g}  median {statistics.median(values):.4g}"


def call_overhead(repeats, out):
    """Per-call time (µs) of the planner call as the harness times it (wall,
    and thread CPU, which a busy machine does not inflate), over one
    episode of env1 run as povbench.run runs it (a worker thread, jobs 1).
    """
    for planner in ("py-idle", "py-touch", "goal-seeker"):
        times = {"wall mean": [], "wall p50": [], "cpu mean": [],
                 "cpu p50": []}
        for _ in range(repeats):
            ep = povbench.run(
                ENV1, out=out, jobs=1, pairs=1, planners=[planner],
                python=[Idle, Touch],
                plugins=["build/libpovbench_goal_seeker.so"]).episodes[0]
            for clock, key in (("wall", "compute_ms"),
                               ("cpu", "compute_cpu_ms")):
                times[f"{clock} mean"].append(ep[key]["mean"] * 1000)
                times[f"{clock} p50"].append(ep[key]["p50"] * 1000)
        print(f"call {planner:12s} ({ep['actions']} calls) µs: " + "; ".join(
            f"{k} {spread(v)}" for k, v in times.items()))


def env_step(repeats, steps=200):
    env = povbench.Env(ENV1, pair=1, sensors=("mask",))
    per_step = []
    for _ in range(repeats):
        env.reset()
        start = time.perf_counter()
        for _ in range(steps):
            _, _, term, trunc, _ = env.step((0.0, 0.3))
            if term or trunc:
                env.reset()
        per_step.append((time.perf_counter() - start) / steps * 1000)
    print(f"Env.step 640x480 mask ms: {spread(per_step)}")


def job_scaling(repeats, pairs, out):
    """The Python goal seeker's run at 1 and 2 jobs, and the C++ plugin's
    beside it as the control: on a shared machine the plugin's speed-up is
    what 2 jobs can give at that moment."""
    for planner in ("py-goal-seeker", "goal-seeker"):
        walls = {1: [], 2: []}
        for _ in range(repeats):
            for jobs in (1, 2):
                r = povbench.run(ENV1, out=out, jobs=jobs, pairs=pairs,
                                 python=[goal_seeker.GoalSeeker],
                                 plugins=["build/libpovbench_goal_seeker.so"],
                                 planners=[planner])
                walls[jobs].append(r.wall_s)
        ratio = [a / b for a, b in zip(walls[1], walls[2])]
        print(f"{planner} on env1, {pairs} pairs: jobs 1 wall s "
              f"{spread(walls[1])}; jobs 2 wall s {spread(walls[2])}; "
              f"speed-up {spread(ratio)}")


def vector_env(repeats, calls, jobs):
    for n in (1, 2, 8, 32):
        env = povbench.VectorEnv(ENV1, n, sensors=("mask",), seed=1,
                                 jobs=jobs)
        env.reset()
        actions = np.tile([0.0, 0.3], (n, 1))
        rates = []
        k = max(3, calls // n)
        for _ in range(repeats):
            start = time.perf_counter()
            for _ in range(k):
                env.step(actions)
            rates.append(n * k / (time.perf_counter() - start))
        print(f"VectorEnv n={n:2d} jobs={jobs} steps/s: {spread(rates)}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--only", default="call,env,jobs,vector")
    parser.add_argument("--vector-jobs", type=int, default=2)
    args = parser.parse_args()
    only = args.only.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "r.json")
        if "call" in only:
            call_overhead(args.repeats, out)
        if "env" in only:
            env_step(args.repeats, 50 if args.quick else 200)
        if "jobs" in only:
            job_scaling(max(2, args.repeats // 2), 2 if args.quick else 6,
                        out)
        if "vector" in only:
            vector_env(args.repeats, 64 if args.quick else 256,
                       args.vector_jobs)


if __name__ == "__main__":
    main()
