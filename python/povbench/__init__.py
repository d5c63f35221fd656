"""povbench from Python: planners in Python, suites run from Python, reports
as pandas DataFrames, and a gym-style environment (docs/python.md).

    import povbench
    report = povbench.run("scenarios/env1.json", out="reports/py.json",
                          python=[MyPlanner], planners=["my-planner"])
    report.summary_frame()
"""

from ._povbench import (CameraModel, InputError, Observation,
                        PlannerContext, RobotSpec, Suite, Trace)
from .planner import Planner
from .report import (Report, load_report, palette, scenario_geometry,
                     trajectory_from_d2, trajectory_samples, trajectory_to_d2)
from .run import RunResult, load_suite, planners, run, run_episode
from .spaces import Box, Dict
from .env import Env, VectorEnv, default_reward

__all__ = [
    "Box", "CameraModel", "Dict", "Env", "InputError", "Observation",
    "Planner", "PlannerContext", "Report", "RobotSpec", "RunResult", "Suite",
    "Trace", "VectorEnv", "default_reward", "load_report", "load_suite",
    "palette", "planners", "run", "run_episode", "scenario_geometry",
    "trajectory_from_d2", "trajectory_samples", "trajectory_to_d2",
]
