"""A goal-seeking planner in Python, the twin of the C++ example plugin
(planners/examples/goal_seeker_plugin.cc): it turns towards the goal and
drives while the ground just ahead is navigable. Run it in a suite next to
the C++ planners:

    PYTHONPATH=build/python:examples/python /usr/bin/python3 \
        examples/python/goal_seeker.py scenarios/env1.json --pairs 5

or from the command line: povbench run scenarios/env1.json \
    --python goal_seeker:GoalSeeker (with examples/python on PYTHONPATH).
"""

import argparse
import math

import povbench


def clear_ahead(mask):
    """True when the bottom-centre quarter of the mask is navigable."""
    h, w = mask.shape
    return bool((mask[h * 3 // 4:, w * 3 // 8:w * 5 // 8] >= 128).all())


def decide(mask, goal, goal_tolerance, v_max, omega_max, gain=1.0,
           speed=0.5):
    """(v, omega) from the mask and the body-frame goal."""
    bearing = math.atan2(goal[1], goal[0])
    omega = max(-omega_max, min(omega_max, gain * bearing))
    facing = abs(bearing) < 0.5
    arrived = math.hypot(goal[0], goal[1]) <= goal_tolerance
    v = speed * v_max if facing and not arrived and clear_ahead(mask) else 0.0
    return v, omega


class GoalSeeker(povbench.Planner):
    name = "py-goal-seeker"
    description = "Example in Python: turn to the goal, drive when clear"
    params = {
        "gain": (1.0, 0.0, 10.0, "omega per rad of goal bearing"),
        "speed": (0.5, 0.0, 1.0, "fraction of v_max when the way is clear"),
    }

    def needs(self):
        return ("mask",)

    def act(self, obs):
        v, omega = decide(obs.mask, obs.goal, obs.goal_tolerance,
                          obs.robot.v_max, obs.robot.omega_max,
                          self.params["gain"], self.params["speed"])
        if obs.trace is not None:  # Only when the harness renders.
            h, w = obs.mask.shape
            box = [(w * 3 // 8, h * 3 // 4), (w * 5 // 8, h * 3 // 4),
                   (w * 5 // 8, h - 1), (w * 3 // 8, h - 1),
                   (w * 3 // 8, h * 3 // 4)]
            obs.trace.polyline("clear-ahead box", box,
                               color=(0, 200, 0) if v > 0 else (220, 0, 0),
                               thickness=2)
            obs.trace.scalar("bearing", math.atan2(obs.goal[1], obs.goal[0]))
        return v, omega


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--pairs", type=int, default=None)
    parser.add_argument("--jobs", type=int, default=None)
    parser.add_argument("--out", default="reports/python-goal-seeker.json")
    args = parser.parse_args()
    report = povbench.run(args.files, out=args.out, pairs=args.pairs,
                          jobs=args.jobs, python=[GoalSeeker],
                          planners=["py-goal-seeker", "povnav"],
                          progress=lambda p: print(
                              f"\r{p['done']}/{p['planned']}", end=""))
    print()
    print(report.summary_frame()[["scenario", "planner", "n",
                                  "success_rate"]].to_string(index=False))


if __name__ == "__main__":
    main()
