"""Tests of the povbench Python module (docs/python.md), run by ctest as
PovbenchPython with Debian's /usr/bin/python3 and PYTHONPATH set to the
build's python/ and examples/python/. Arguments: SOURCE_DIR BINARY_DIR."""

import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import goal_seeker
import povbench

SOURCE = os.environ.get("POVBENCH_SOURCE_DIR", os.getcwd())
BUILD = os.environ.get("POVBENCH_BUILD_DIR", os.path.join(SOURCE, "build"))
SMALL = os.path.join(SOURCE, "test/python/data/small.json")
EVERY_SHAPE = os.path.join(SOURCE, "test/python/data/every_shape.json")
ENV1 = os.path.join(SOURCE, "scenarios/env1.json")
PLUGIN = os.path.join(BUILD, "libpovbench_goal_seeker.so")
POVBENCH = os.path.join(BUILD, "povbench")

# What must agree between two runs of the same episodes (compute times
# depend on the machine).
KEYS = ("scenario", "pair", "repeat", "outcome", "reason", "time_s",
        "path_length_m", "spl", "final_distance_m", "actions", "collisions")


def outcomes(report, planner):
    return [{k: e.get(k) for k in KEYS if k != "planner"}
            for e in report.episodes if e["planner"] == planner]


class Raising(povbench.Planner):
    """Drives ahead and raises at its fourth call."""
    name = "py-raising"

    def reset(self, context):
        self.calls = 0

    def act(self, obs):
        self.calls += 1
        if self.calls == 4:
            raise ValueError("boom at call 4")
        return (0.2, 0.0)


class Recorder(povbench.Planner):
    """Keeps copies of its first observation's images and the views."""
    name = "py-recorder"
    seen = []

    def needs(self):
        return ("mask", "depth", "labels")

    def act(self, obs):
        if not Recorder.seen:
            Recorder.seen.append({
                "mask": obs.mask.copy(), "depth": obs.depth.copy(),
                "labels": obs.labels.copy(), "writeable": obs.mask.flags.writeable,
                "owns": obs.mask.flags.owndata, "view": obs,
                "goal": obs.goal, "camera": (obs.camera.width, obs.camera.height)})
        raise RuntimeError("enough")


class LaserRecorder(povbench.Planner):
    """Keeps a copy of its first scan and the beams' bearings."""
    name = "py-laser-recorder"
    seen = []

    def needs(self):
        return ("laser",)

    def act(self, obs):
        if not LaserRecorder.seen:
            LaserRecorder.seen.append({
                "scan": obs.scan.copy(), "angles": obs.scan_angles,
                "writeable": obs.scan.flags.writeable, "mask": obs.mask})
        raise RuntimeError("enough")


class TmpDir(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="povbench-py-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def out(self, name):
        return os.path.join(self.dir, name)


class GoalSeekerTest(TmpDir):
    def test_python_goal_seeker_ends_as_the_cpp_plugin_on_every_pair(self):
        report = povbench.run(SMALL, out=self.out("r.json"), jobs=2,
                              python=[goal_seeker.GoalSeeker],
                              plugins=[PLUGIN],
                              planners=["py-goal-seeker", "goal-seeker"])
        py, cpp = outcomes(report, "py-goal-seeker"), outcomes(report,
                                                              "goal-seeker")
        self.assertEqual(len(py), 6)
        self.assertEqual(py, cpp)
        # Not all of one kind, so the comparison says something.
        self.assertGreater(len({e["outcome"] for e in py}), 1)

    def test_jobs_do_not_change_python_results(self):
        one = povbench.run(SMALL, out=self.out("1.json"), jobs=1, pairs=3,
                           python=[goal_seeker.GoalSeeker],
                           planners=["py-goal-seeker"])
        two = povbench.run(SMALL, out=self.out("2.json"), jobs=2, pairs=3,
                           python=[goal_seeker.GoalSeeker],
                           planners=["py-goal-seeker"])
        self.assertEqual(outcomes(one, "py-goal-seeker"),
                         outcomes(two, "py-goal-seeker"))

    def test_python_planner_is_listed_with_its_parameters(self):
        listed = {p["type"]: p for p in povbench.planners(
            python=[goal_seeker.GoalSeeker])}
        self.assertIn("povnav", listed)
        seeker = listed["py-goal-seeker"]
        self.assertEqual(seeker["origin"], "python:goal_seeker:GoalSeeker")
        self.assertEqual([p["name"] for p in seeker["params"]],
                         ["gain", "speed"])


class PlannerErrorTest(TmpDir):
    def test_an_exception_in_act_ends_the_episode_and_the_run_goes_on(self):
        report = povbench.run(SMALL, out=self.out("r.json"), pairs=2,
                              python=[Raising, goal_seeker.GoalSeeker],
                              planners=["py-raising", "py-goal-seeker"])
        raising = [e for e in report.episodes if e["planner"] == "py-raising"]
        self.assertEqual(len(raising), 2)
        for e in raising:
            self.assertEqual(e["outcome"], "planner_error")
            self.assertEqual(e["reason"],
                             "the planner threw: ValueError: boom at call 4")
            self.assertEqual(e["actions"], 3)  # The fourth call threw.
        seeker = [e for e in report.episodes
                  if e["planner"] == "py-goal-seeker"]
        self.assertEqual(len(seeker), 2)
        self.assertTrue(all(e["outcome"] != "planner_error" for e in seeker))
        # The report on disk is whole.
        self.assertEqual(len(povbench.load_report(self.out("r.json")).episodes),
                         4)


class ObservationTest(TmpDir):
    def test_views_equal_the_cli_camera_images_pixel_for_pixel(self):
        Recorder.seen.clear()
        episode = povbench.run_episode(ENV1, "py-recorder", pair=2,
                                       python=[Recorder])
        self.assertEqual(episode["outcome"], "planner_error")
        seen = Recorder.seen[0]
        view_dir = self.out("view")
        subprocess.run([POVBENCH, "view", ENV1, "--pair", "2", "--out",
                        view_dir], check=True, capture_output=True)
        from PIL import Image
        mask = np.array(Image.open(os.path.join(view_dir, "mask.png")))
        depth_mm = np.array(Image.open(os.path.join(view_dir, "depth.png")))
        self.assertEqual(seen["camera"], (640, 480))
        self.assertEqual(seen["mask"].shape, (480, 640))
        self.assertEqual(seen["mask"].dtype, np.uint8)
        np.testing.assert_array_equal(seen["mask"], mask)
        self.assertEqual(seen["depth"].dtype, np.float32)
        # depth.png holds millimetres, rounded as OpenCV rounds.
        expected = np.clip(np.rint(seen["depth"].astype(np.float64) * 1000),
                           0, 65535).astype(np.uint16)
        np.testing.assert_array_equal(expected, depth_mm.astype(np.uint16))
        # env1's only navigable class is grass (1): the mask is its labels.
        np.testing.assert_array_equal(seen["mask"] == 255,
                                      seen["labels"] == 1)
        # Views, not copies, read-only, and dead after act().
        self.assertFalse(seen["writeable"])
        self.assertFalse(seen["owns"])
        with self.assertRaises(RuntimeError):
            seen["view"].mask

    def test_laser_scan_is_the_hand_computed_one(self):
        # An empty 20 x 10 m walled arena, the robot at (5, 5) facing +x:
        # the sensor is 0.12 m ahead (the Jackal default), at (5.12, 5).
        path = os.path.join(self.dir, "laser.json")
        with open(path, "w") as f:
            json.dump({"schema": "povbench.scenario/1", "name": "laser",
                       "arena": {"size": [20, 10], "walls": True},
                       "ground": {"class": "grass"}, "navigable": ["grass"],
                       "pairs": [{"start": [5, 5, 0], "goal": [15, 5]}]}, f)
        LaserRecorder.seen.clear()
        povbench.run_episode(path, "py-laser-recorder", pair=0,
                             python=[LaserRecorder])
        seen = LaserRecorder.seen[0]
        scan, angles = seen["scan"], seen["angles"]
        self.assertEqual(scan.shape, (720,))
        self.assertEqual(scan.dtype, np.float32)
        self.assertFalse(seen["writeable"])
        self.assertIsNone(seen["mask"])  # Only what needs() names.
        self.assertAlmostEqual(angles[0], -0.75 * math.pi, places=12)
        self.assertAlmostEqual(angles[-1], 0.75 * math.pi, places=12)
        for k in (100, 300, 359, 360, 500, 700):
            a = angles[k]
            # The first wall face the beam meets: x = 20 or 0, y = 10 or 0.
            tx = (20 - 5.12) / math.cos(a) if math.cos(a) > 1e-9 else (
                -5.12 / math.cos(a) if math.cos(a) < -1e-9 else math.inf)
            ty = 5 / abs(math.sin(a)) if abs(math.sin(a)) > 1e-9 else math.inf
            self.assertAlmostEqual(float(scan[k]), min(tx, ty), delta=2e-3,
                                   msg=f"beam {k}")

    def test_goal_is_in_the_body_frame(self):
        Recorder.seen.clear()
        povbench.run_episode(SMALL, "py-recorder", pair=1, python=[Recorder])
        env = povbench.Env(SMALL, pair=1)
        obs, _ = env.reset()
        goal = Recorder.seen[0]["goal"]
        np.testing.assert_array_equal(obs["goal"], goal)
        # Perfect odometry: the body-frame distance is the true one.
        self.assertAlmostEqual(math.hypot(*goal), env._core.goal_distance,
                               places=9)


class EnvTest(unittest.TestCase):
    def test_an_env_episode_driven_by_the_goal_seeker_equals_the_harness(self):
        for pair in (0, 1, 5):
            harness = povbench.run_episode(SMALL, "py-goal-seeker", pair=pair,
                                           python=[goal_seeker.GoalSeeker])
            env = povbench.Env(SMALL, pair=pair)
            obs, info = env.reset()
            robot = env.robot
            done = False
            while not done:
                action = goal_seeker.decide(
                    obs["mask"], obs["goal"], env.goal_tolerance,
                    robot.v_max, robot.omega_max)
                obs, reward, terminated, truncated, info = env.step(action)
                done = terminated or truncated
            episode = info["episode"]
            for key in KEYS:
                if key != "scenario":
                    self.assertEqual(episode[key], harness[key], key)

    def test_spaces_follow_the_gymnasium_contract(self):
        with open(SMALL) as f:
            doc = json.load(f)
        env = povbench.Env(SMALL, pair=0, sensors=("mask", "depth"))
        act = env.action_space
        self.assertEqual(act.shape, (2,))
        self.assertEqual(act.dtype, np.float64)
        # The robot's defaults (docs/formats.md): v_max 1, omega_max 1.5.
        np.testing.assert_allclose(act.low, [-1.0, -1.5])
        np.testing.assert_allclose(act.high, [1.0, 1.5])
        h, w = doc["camera"]["height"], doc["camera"]["width"]
        self.assertEqual(env.observation_space["mask"].shape, (h, w))
        self.assertEqual(env.observation_space["depth"].dtype, np.float32)
        result = env.reset(seed=7)
        self.assertIsInstance(result, tuple)
        obs, info = result
        self.assertIsInstance(info, dict)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(set(obs), {"mask", "depth", "goal", "velocity",
                                    "time"})
        act.seed(3)
        step = env.step(act.sample())
        self.assertEqual(len(step), 5)
        obs, reward, terminated, truncated, info = step
        self.assertIsInstance(reward, float)
        self.assertIsInstance(terminated, bool)
        self.assertIsInstance(truncated, bool)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertAlmostEqual(obs["time"], 0.1)  # One control tick.
        frame = env.render()
        self.assertEqual(frame.ndim, 3)
        self.assertEqual(frame.shape[2], 3)
        self.assertEqual(frame.dtype, np.uint8)

    def test_default_reward_is_progress_and_a_collision_penalty(self):
        env = povbench.Env(SMALL, pair=1)
        env.reset()
        before = env._core.goal_distance
        _, reward, _, _, info = env.step((1.0, 0.0))
        self.assertAlmostEqual(reward, before - env._core.goal_distance)
        self.assertAlmostEqual(
            povbench.default_reward({"progress_m": 0.1,
                                     "outcome": "collision"}), 0.1 - 10.0)
        custom = povbench.Env(SMALL, pair=1, reward=lambda i: 42.0)
        custom.reset()
        self.assertEqual(custom.step((0.0, 0.0))[1], 42.0)

    def test_an_action_beyond_the_limits_ends_as_planner_error(self):
        env = povbench.Env(SMALL, pair=1)
        env.reset()
        _, _, terminated, _, info = env.step((5.0, 0.0))
        self.assertTrue(terminated)
        self.assertEqual(info["outcome"], "planner_error")


class OutcomeTest(TmpDir):
    """The outcomes Env knows are the C++ table's (report/outcome.h)."""

    def test_every_outcome_terminates_or_truncates_an_env_episode(self):
        from povbench import env as env_module
        names = [o["name"] for o in povbench._povbench.OUTCOMES]
        self.assertEqual(len(names), len(set(names)))
        self.assertEqual(set(env_module._TERMINAL) | set(env_module._TRUNCATING),
                         set(names))
        self.assertFalse(set(env_module._TERMINAL) & set(env_module._TRUNCATING))
        self.assertEqual(set(env_module._TRUNCATING),
                         {"timeout", "planner_timeout"})
        with open(os.path.join(SOURCE, "docs/schemas/report.schema.json")) as f:
            schema = json.load(f)
        episode = schema["definitions"]["episode"]["properties"]
        self.assertEqual(set(episode["outcome"]["enum"]), set(names))

    def test_an_episode_past_the_wall_clock_limit_is_truncated(self):
        suite = self.out("limited.json")
        with open(suite, "w") as f:
            json.dump({"schema": "povbench.suite/1", "name": "limited",
                       "scenarios": [SMALL], "planners": [{"type": "dwa"}],
                       "limits": {"episode_s": 0.05}}, f)
        env = povbench.Env(suite, pair=1)
        env.reset()
        time.sleep(0.1)
        _, _, terminated, truncated, info = env.step((0.0, 0.0))
        self.assertEqual(info["outcome"], "planner_timeout")
        self.assertTrue(truncated)
        self.assertFalse(terminated)


class VectorEnvTest(unittest.TestCase):
    def test_batches_reset_finished_envs_and_repeat_with_the_seed(self):
        a = povbench.VectorEnv(SMALL, 3, seed=5, jobs=2)
        b = povbench.VectorEnv(SMALL, 3, seed=5, jobs=1)
        obs_a, _ = a.reset()
        obs_b, _ = b.reset()
        self.assertEqual(obs_a["mask"].shape, (3, 120, 160))
        self.assertEqual(obs_a["goal"].shape, (3, 2))
        np.testing.assert_array_equal(obs_a["mask"], obs_b["mask"])
        # Full speed ahead: somebody collides or arrives soon.
        actions = np.tile([1.0, 0.0], (3, 1))
        ended = None
        for _ in range(400):
            obs_a, r_a, term, trunc, info = a.step(actions)
            obs_b, r_b, _, _, _ = b.step(actions)
            np.testing.assert_array_equal(r_a, r_b)
            np.testing.assert_array_equal(obs_a["mask"], obs_b["mask"])
            if term.any() or trunc.any():
                ended = int(np.flatnonzero(term | trunc)[0])
                break
        self.assertIsNotNone(ended)
        self.assertIsNotNone(info["final"][ended])
        self.assertIn(info["outcome"][ended],
                      ("collision", "success", "stuck"))
        # Reset at once: its observation is the new episode's first.
        self.assertEqual(obs_a["time"][ended], 0.0)


class InterruptTest(TmpDir):
    def test_ctrl_c_leaves_a_valid_report_that_resume_completes(self):
        out = self.out("r.json")
        seen = []

        def progress(p):
            seen.append(p)
            if p["done"] == 1 and not p["finished"]:
                os.kill(os.getpid(), signal.SIGINT)
                # The run waits here (progress is called under its lock)
                # while the main thread takes the signal: no further
                # episode can finish first, however fast the machine.
                time.sleep(0.3)

        with self.assertRaises(KeyboardInterrupt):
            povbench.run(SMALL, out=out, jobs=1, progress=progress,
                         python=[goal_seeker.GoalSeeker],
                         planners=["py-goal-seeker"])
        partial = povbench.load_report(out)
        self.assertGreaterEqual(len(partial.episodes), 1)
        self.assertLess(len(partial.episodes), 6)
        self.assertTrue(seen[-1]["interrupted"])
        rest = povbench.run(SMALL, out=out, jobs=1, resume=True,
                            python=[goal_seeker.GoalSeeker],
                            planners=["py-goal-seeker"])
        self.assertEqual(rest.skipped, len(partial.episodes))
        self.assertEqual(len(rest.episodes), 6)


SUITE = os.path.join(SOURCE, "test/python/data/suite.json")


class CliTest(TmpDir):
    """The povbench binary hosts Python planners through its bridge."""

    def cli(self, *args):
        env = dict(os.environ)
        return subprocess.run([POVBENCH, *args], capture_output=True,
                              text=True, env=env)

    def test_planners_lists_a_python_class(self):
        listed = self.cli("planners", "--json", "--python",
                          "goal_seeker:GoalSeeker")
        self.assertEqual(listed.returncode, 0, listed.stderr)
        types = {p["type"]: p["origin"] for p in json.loads(listed.stdout)}
        self.assertEqual(types["py-goal-seeker"],
                         "python:goal_seeker:GoalSeeker")
        self.assertIn("povnav", types)

    def test_a_missing_module_is_bad_input(self):
        failed = self.cli("planners", "--python", "no_such_module:Planner")
        self.assertEqual(failed.returncode, 2)
        self.assertEqual(failed.stderr.strip(),
                         "povbench: --python: no_such_module:Planner: "
                         "ModuleNotFoundError: No module named "
                         "'no_such_module'")

    def test_a_suite_entry_naming_a_class_runs_as_from_python(self):
        out = self.out("cli.json")
        ran = self.cli("run", SUITE, "--out", out, "--quiet", "--pairs", "2",
                       "--jobs", "2", "--planners", "seeker-fast,py-goal-seeker")
        self.assertEqual(ran.returncode, 0, ran.stderr)
        cli = povbench.load_report(out)
        py = povbench.run(SUITE, out=self.out("py.json"), pairs=2, jobs=1,
                          planners=["seeker-fast", "py-goal-seeker"])
        for planner in ("seeker-fast", "py-goal-seeker"):
            self.assertEqual(outcomes(cli, planner), outcomes(py, planner))
            self.assertEqual(len(outcomes(cli, planner)), 2)
        # The faster variant really ran with its own parameter.
        self.assertNotEqual(outcomes(cli, "seeker-fast"),
                            outcomes(cli, "py-goal-seeker"))

    def test_render_loads_the_python_planner_the_report_names(self):
        out = self.out("r.json")
        ran = self.cli("run", SMALL, "--python", "goal_seeker:GoalSeeker",
                       "--planners", "py-goal-seeker", "--pairs", "2",
                       "--out", out, "--quiet")
        self.assertEqual(ran.returncode, 0, ran.stderr)
        png = self.out("tick.png")
        # No --python: the report's echo names python:goal_seeker:GoalSeeker.
        drawn = self.cli("render", "tick", out, "--episode",
                         "small:1:py-goal-seeker", "--tick", "5", "--out", png)
        self.assertEqual(drawn.returncode, 0, drawn.stderr)
        from PIL import Image
        image = np.array(Image.open(png).convert("RGB"))
        # The goal seeker's trace draws its clear-ahead box in pure green
        # (driving) or red (not): one of them is in the picture.
        green = np.all(image == (0, 200, 0), axis=-1).sum()
        red = np.all(image == (220, 0, 0), axis=-1).sum()
        self.assertGreater(green + red, 50)

    def test_an_unloaded_python_entry_is_bad_input(self):
        with open(SUITE) as f:
            doc = json.load(f)
        doc["scenarios"] = [SMALL]
        doc["planners"] = [{"python": "goal_seeker:NoSuchClass"}]
        bad = self.out("bad-suite.json")
        with open(bad, "w") as f:
            json.dump(doc, f)
        with self.assertRaises(povbench.InputError) as caught:
            povbench.load_suite(bad)
        self.assertEqual(caught.exception.place, "planners[0].python")


class SelfInterrupting(povbench.Planner):
    """Sends Ctrl-C to its own process at its third call."""
    name = "py-self-interrupting"

    def reset(self, context):
        self.calls = 0

    def act(self, obs):
        self.calls += 1
        if self.calls == 3:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.3)  # The main thread takes it meanwhile.
        return (0.0, 0.0)


class EpisodeInterruptTest(unittest.TestCase):
    def test_ctrl_c_during_run_episode_interrupts_it(self):
        # Not a planner_error: act() runs off the main thread, which
        # raises the KeyboardInterrupt once the episode has stopped.
        with self.assertRaises(KeyboardInterrupt):
            povbench.run_episode(SMALL, "py-self-interrupting", pair=0,
                                 python=[SelfInterrupting])


class InputErrorTest(TmpDir):
    def test_bad_input_raises_input_error_as_the_cli_reports_it(self):
        with open(SMALL) as f:
            doc = json.load(f)
        doc["episodes"]["time_limit"] = -3
        bad = self.out("bad.json")
        with open(bad, "w") as f:
            json.dump(doc, f)
        cli = subprocess.run([POVBENCH, "run", bad, "--out",
                              self.out("x.json")], capture_output=True,
                             text=True)
        self.assertEqual(cli.returncode, 2)
        with self.assertRaises(povbench.InputError) as caught:
            povbench.load_suite(bad)
        error = caught.exception
        self.assertIsInstance(error, ValueError)
        self.assertEqual(error.file, bad)
        self.assertEqual(error.place, "episodes.time_limit")
        self.assertIn("-3", error.problem)
        self.assertEqual(cli.stderr.strip(), "povbench: " + str(error))
        self.assertTrue(str(error).endswith(error.problem))

    def test_an_unknown_variant_names_the_keyword(self):
        with self.assertRaises(povbench.InputError) as caught:
            povbench.run(SMALL, out=self.out("r.json"), planners=["nope"])
        self.assertEqual(caught.exception.file, "povbench.run")
        self.assertEqual(caught.exception.place, "planners")
        self.assertIn("nope", caught.exception.problem)

    def test_a_bad_report_raises_input_error(self):
        path = self.out("r.json")
        with open(path, "w") as f:
            json.dump({"schema": "povbench.report/0"}, f)
        with self.assertRaises(povbench.InputError) as caught:
            povbench.load_report(path)
        self.assertEqual(caught.exception.file, path)


class ReportTest(TmpDir):
    def test_frames_have_a_row_per_episode_and_typed_columns(self):
        povbench.run(SMALL, out=self.out("r.json"), pairs=3,
                     python=[goal_seeker.GoalSeeker],
                     plugins=[PLUGIN], planners=["py-goal-seeker",
                                                 "goal-seeker"])
        report = povbench.load_report(self.out("r.json"))
        with open(self.out("r.json")) as f:
            raw = json.load(f)
        episodes = report.episodes_frame()
        self.assertEqual(len(episodes), len(raw["episodes"]))
        self.assertEqual(len(episodes), 6)
        self.assertEqual(str(episodes["pair"].dtype), "int64")
        self.assertEqual(str(episodes["outcome"].dtype), "string")
        self.assertEqual(str(episodes["time_s"].dtype), "float64")
        self.assertEqual(list(episodes["time_s"]),
                         [e["time_s"] for e in raw["episodes"]])
        self.assertIn("compute_ms.p50", episodes.columns)
        summary = report.summary_frame()
        self.assertEqual(len(summary), len(raw["summary"]))
        # One row per (scenario, planner), "all" pooled when there are
        # several scenarios only.
        self.assertEqual(sorted(summary["planner"]),
                         ["goal-seeker", "py-goal-seeker"])
        self.assertEqual(list(summary["n"]), [3, 3])

    def episode(self, **trajectory):
        return {"scenario": "env1", "pair": 0, "planner": "povnav",
                "outcome": "success", **trajectory}

    def test_trajectories_read_the_same_from_either_form(self):
        # Second differences of thousandths, summed twice by hand: t 0, 100,
        # 200 ms; x 1000, 1050, 1100 mm; yaw 100, 100, 90 mrad; v 0, 500,
        # 500 mm/s; y and omega 0.
        d2 = [0, 1000, 0, 100, 0, 0,
              100, -950, 0, -100, 500, 0,
              0, 0, 0, -10, -500, 0]
        expected = [[0.0, 1.0, 0.0, 0.1, 0.0, 0.0],
                    [0.1, 1.05, 0.0, 0.1, 0.5, 0.0],
                    [0.2, 1.1, 0.0, 0.09, 0.5, 0.0]]
        for name, episode in (("new", self.episode(trajectory_d2=d2)),
                              ("old", self.episode(trajectory=expected))):
            with open(self.out(name + ".json"), "w") as f:
                json.dump({"schema": "povbench.report/1",
                           "episodes": [episode]}, f)
            report = povbench.load_report(self.out(name + ".json"))
            self.assertEqual(report.episodes[0]["trajectory"], expected, name)
            self.assertNotIn("trajectory_d2", report.episodes[0])
        self.assertEqual(povbench.report.trajectory_samples(
            self.episode(trajectory_d2=d2)), expected)


class ReportCodecTest(TmpDir):
    """The C++ codec of trajectory_d2, the scenario geometry's reader and the
    palette, bound to Python (python/bind_report.cc)."""

    # As in ReportTest: second differences of thousandths, summed by hand.
    D2 = [0, 1000, 0, 100, 0, 0,
          100, -950, 0, -100, 500, 0,
          0, 0, 0, -10, -500, 0]
    SAMPLES = [[0.0, 1.0, 0.0, 0.1, 0.0, 0.0],
               [0.1, 1.05, 0.0, 0.1, 0.5, 0.0],
               [0.2, 1.1, 0.0, 0.09, 0.5, 0.0]]

    def test_d2_decodes_and_encodes_as_the_reports_do(self):
        self.assertEqual(povbench.trajectory_from_d2(self.D2), self.SAMPLES)
        self.assertEqual(povbench.trajectory_to_d2(self.SAMPLES), self.D2)
        self.assertEqual(povbench.trajectory_from_d2([]), [])
        with self.assertRaises(ValueError):
            povbench.trajectory_from_d2(self.D2[:-1])
        with self.assertRaises(TypeError):
            povbench.trajectory_from_d2([0.5] * 6)

    def test_a_compacted_report_decodes_to_its_run_trajectories(self):
        povbench.run(SMALL, out=self.out("r.json"), pairs=2, trajectories=True,
                     plugins=[PLUGIN], planners=["goal-seeker"])
        merge = subprocess.run(
            [POVBENCH, "merge", "--compact-trajectories", "--out",
             self.out("c.json"), self.out("r.json")], capture_output=True)
        self.assertEqual(merge.returncode, 0, merge.stderr)
        with open(self.out("r.json")) as f:
            full = json.load(f)["episodes"]
        with open(self.out("c.json")) as f:
            compact = json.load(f)["episodes"]
        for a, b in zip(full, compact):
            samples = povbench.trajectory_from_d2(b["trajectory_d2"])
            self.assertEqual(povbench.trajectory_to_d2(samples),
                             b["trajectory_d2"])
            self.assertEqual(len(samples), len(a["trajectory"]))
            for s, t in zip(samples, a["trajectory"]):
                for x, y in zip(s, t):  # Thousandths of what the run wrote.
                    self.assertLessEqual(abs(x - y), 0.0005 + 1e-9)

    def test_geometry_reads_with_defaults_and_draws_old_reports(self):
        g = povbench.scenario_geometry({})
        self.assertEqual(g["arena"], [30.0, 30.0])
        self.assertEqual(g["ground"], "grass")
        self.assertEqual(g["goal_tolerance"], 0.5)
        old = {"obstacles": [{"class": "tree", "shape": "circle",
                              "center": [1, 2], "radius": 0.5}]}
        draw = povbench.scenario_geometry(old)["obstacles"][0]["draw"]
        self.assertEqual(draw, {"discs": [[1.0, 2.0, 0.5]], "polygons": []})

    def test_palette_is_the_renders(self):
        colours = povbench.palette()
        self.assertEqual(colours["tracks"][:2], ["#0072b2", "#d55e00"])
        self.assertEqual(colours["start"], "#00a000")
        self.assertEqual(colours["goal"], "#dc0000")


class PlotTest(TmpDir):
    """scripts/plot_report.py draws a scenario with every shape kind from the
    report's generic drawing."""

    def test_every_shape_kind_is_drawn_in_its_class_colour(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Circle, Polygon
        sys.path.insert(0, os.path.join(SOURCE, "scripts"))
        import plot_report

        povbench.run(EVERY_SHAPE, out=self.out("r.json"), trajectories=True,
                     plugins=[PLUGIN], planners=["goal-seeker"])
        with open(self.out("r.json")) as f:
            report = json.load(f)
        raw = report["context"]["scenarios"]["every_shape"]
        geometry = povbench.scenario_geometry(raw)
        fig, ax = plt.subplots()
        for o in geometry["obstacles"]:
            plot_report.draw_obstacle(
                ax, o, plot_report.class_colour(report, o["class"]))
        circles = [p for p in ax.patches if isinstance(p, Circle)]
        polygons = [p for p in ax.patches if isinstance(p, Polygon)]
        plt.close(fig)
        # Tree and person as circles, rock (a box) and building as polygons.
        self.assertEqual(len(circles), 2)
        self.assertEqual(len(polygons), 2)
        self.assertEqual(circles[0].center, (4.0, 8.0))
        self.assertEqual(circles[0].radius, 0.6)
        tree = tuple(c / 255 for c in report["context"]["classes"]["tree"])
        self.assertEqual(tuple(circles[0].get_facecolor()[:3]), tree)
        self.assertEqual(len(polygons[0].get_xy()), 5)  # Closed: 4 + 1.
        # The whole figure, as scripts/plot makes it.
        plot_report.style()
        plot_report.expand_trajectories(report)
        plot_report.trajectories(report, self.dir, "every_shape")
        self.assertTrue(os.path.exists(
            os.path.join(self.dir, "trajectories_every_shape.png")))


class PlotAnyReportTest(TmpDir):
    """scripts/plot_report.py makes every figure of any valid report: 0 %,
    100 % and mixed success, one scenario and two, one trial a pair and
    two. The 0 % and 100 % reports are a run's episodes with every outcome
    set, summarised again by `povbench merge`."""

    def run_report(self, name, repeats):
        suite = {"schema": "povbench.suite/1", "name": name,
                 "scenarios": [SMALL, EVERY_SHAPE],
                 "planners": [{"type": "goal-seeker"}, {"type": "dwa"}]}
        path = self.out(name + "_suite.json")
        with open(path, "w") as f:
            json.dump(suite, f)
        povbench.run(path, out=self.out(name + ".json"), pairs=2, jobs=2,
                     repeats=repeats, plugins=[PLUGIN], trajectories=True)
        return self.out(name + ".json")

    def variant(self, source, name, outcome=None, scenario=None):
        """The report `source` with every outcome set to `outcome` and/or
        only `scenario` kept, summarised again."""
        with open(source) as f:
            report = json.load(f)
        if scenario:
            report["episodes"] = [e for e in report["episodes"]
                                  if e["scenario"] == scenario]
            report["context"]["order"]["scenarios"] = [scenario]
        for e in report["episodes"]:
            if outcome:
                e["outcome"] = outcome
                e["reason"] = "" if outcome == "success" else "collided"
        edited = self.out(name + "_edited.json")
        with open(edited, "w") as f:
            json.dump(report, f)
        merged = subprocess.run([POVBENCH, "merge", "--out", self.out(name + ".json"),
                                 edited], capture_output=True, text=True)
        self.assertEqual(merged.returncode, 0, merged.stderr)
        return self.out(name + ".json")

    def plot(self, report):
        out = os.path.join(self.dir, os.path.basename(report) + "_figures")
        done = subprocess.run(
            ["/usr/bin/python3", os.path.join(SOURCE, "scripts/plot_report.py"),
             report, "--out", out, "--tasks", "small,every_shape", "--maps", "all"],
            capture_output=True, text=True,
            env=dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python")))
        self.assertEqual(done.returncode, 0, report + ": " + done.stderr)
        return set(os.listdir(out))

    def test_every_figure_of_every_kind_of_report(self):
        once = self.run_report("once", None)
        twice = self.run_report("twice", 2)
        reports = {
            "mixed": once, "repeats": twice,
            "none": self.variant(once, "none", outcome="collision"),
            "all": self.variant(once, "all", outcome="success"),
            "all_repeats": self.variant(twice, "all_repeats", outcome="success"),
            "one_scenario": self.variant(once, "one", scenario="small"),
        }
        for name, report in reports.items():
            with open(report) as f:
                rates = {r["success_rate"] for r in json.load(f)["summary"]}
            if name == "none":
                self.assertEqual(rates, {0.0})
            if name.startswith("all"):
                self.assertEqual(rates, {1.0})
            files = self.plot(report)
            for figure in ("success_rate", "compute_time", "distributions"):
                self.assertIn(figure + ".png", files, name)
                self.assertIn(figure + ".svg", files, name)
            self.assertIn("trajectories_small.png", files, name)
            if "repeats" in name:
                self.assertIn("sensitivity.png", files, name)
            if name == "one_scenario":
                self.assertNotIn("trajectories_every_shape.png", files)


if __name__ == "__main__":
    unittest.main()
