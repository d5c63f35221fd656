"""A gym-style environment on povbench's episodes (docs/python.md)."""

import numpy as np

from . import _povbench
from .run import load_suite
from .spaces import Box, Dict

# How each outcome ends an episode, from the C++ outcome table
# (report/outcome.h): by the robot's or the planner's doing (Gymnasium's
# "terminated"), or by a cutoff of simulated or wall-clock time
# ("truncated"). Every outcome is one or the other.
_TERMINAL = tuple(o["name"] for o in _povbench.OUTCOMES
                  if o["env_end"] == "terminated")
_TRUNCATING = tuple(o["name"] for o in _povbench.OUTCOMES
                    if o["env_end"] == "truncated")

COLLISION_PENALTY = 10.0
SUCCESS_BONUS = 10.0


def default_reward(info):
    """The default reward of one step: the progress towards the goal (m of
    distance to it shed), a bonus of SUCCESS_BONUS on arriving and a
    penalty of COLLISION_PENALTY on a collision. Replace it with
    Env(reward=f), f(info) -> float; info holds "progress_m",
    "goal_distance_m", "outcome" (None while the episode runs) and more."""
    reward = info["progress_m"]
    if info["outcome"] == "success":
        reward += SUCCESS_BONUS
    elif info["outcome"] == "collision":
        reward -= COLLISION_PENALTY
    return reward


def _suite(scenario, plugins=None):
    if isinstance(scenario, _povbench.Suite):
        return scenario
    return load_suite(scenario, plugins=plugins)


def _observation_space(sensors, camera, robot):
    h, w = camera.height, camera.width
    spaces = {}
    if "mask" in sensors:
        spaces["mask"] = Box(0, 255, (h, w), np.uint8)
    if "labels" in sensors:
        spaces["labels"] = Box(0, 255, (h, w), np.uint8)
    if "depth" in sensors:
        spaces["depth"] = Box(0.0, camera.depth_range, (h, w), np.float32)
    # float64: the numbers a planner gets, so that an Env episode driven
    # by a planner's decisions is the harness's episode bit for bit.
    spaces["goal"] = Box(-np.inf, np.inf, (2,), np.float64)
    # Measured velocities may overshoot the limits a little.
    spaces["velocity"] = Box(-np.inf, np.inf, (2,), np.float64)
    spaces["time"] = Box(0.0, np.inf, (), np.float64)
    return Dict(spaces)


def _action_space(robot):
    return Box(np.array([-robot.v_max, -robot.omega_max], np.float64),
               np.array([robot.v_max, robot.omega_max], np.float64), (2,),
               np.float64)


class Env:
    """One scenario's episodes, stepped by the caller, Gymnasium style.

    Env(scenario, pair=None, sensors=("mask",), reward=default_reward)
      scenario: a scenario or suite file (a suite's segmentation and
        odometry apply, and its first scenario unless `name` is given), or
        a Suite from load_suite.
      pair: the pair every episode starts on; None draws one per reset.
    reset(seed=None) -> (obs, info); with no seed (and a fixed pair) the
      episode is the harness's own: the same noise, the same outcome for
      the same actions. step(action) -> (obs, reward, terminated,
      truncated, info); action = (v, omega). render() -> RGB array of the
      map (render_mode="map") or the planning image ("planning").
    obs: {"mask"/"labels"/"depth": (H, W) arrays as asked, "goal": (2,)
      body-frame goal, "velocity": (2,) measured v and omega, "time"}.
    An action beyond the robot's limits ends the episode as planner_error,
    as the harness does.
    """

    metadata = {"render_modes": ["map", "planning"]}

    def __init__(self, scenario, pair=None, sensors=("mask",),
                 reward=default_reward, render_mode="map", name="",
                 plugins=None):
        self.sensors = tuple(sensors)
        self._core = _povbench._Env(_suite(scenario, plugins), name,
                                    list(self.sensors))
        self.pair = pair
        self.reward_fn = reward
        self.render_mode = render_mode
        self.camera = self._core.camera
        self.robot = self._core.robot
        self.goal_tolerance = self._core.goal_tolerance
        self.observation_space = _observation_space(self.sensors, self.camera,
                                                    self.robot)
        self.action_space = _action_space(self.robot)
        self._rng = np.random.default_rng()
        self._distance = None

    @property
    def pair_count(self):
        return self._core.pair_count

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        pair = self.pair
        if options and "pair" in options:
            pair = options["pair"]
        if pair is None:
            pair = int(self._rng.integers(self._core.pair_count))
        self._core.reset(int(pair), seed)
        self._distance = self._core.goal_distance
        return self._core.observation(), self._info(None, 0.0)

    def step(self, action):
        v, omega = (float(a) for a in action)
        self._core.step(v, omega)
        distance = self._core.goal_distance
        outcome = self._core.result()["outcome"] if self._core.done else None
        info = self._info(outcome, self._distance - distance)
        self._distance = distance
        terminated = outcome in _TERMINAL
        truncated = outcome in _TRUNCATING
        return (self._core.observation(), float(self.reward_fn(info)),
                terminated, truncated, info)

    def _info(self, outcome, progress):
        info = {"pair": self._core.pair, "outcome": outcome,
                "progress_m": progress,
                "goal_distance_m": self._core.goal_distance}
        if outcome is not None:
            info["episode"] = self._core.result()
        return info

    def render(self):
        if self.render_mode == "planning":
            return self._core.render_planning()
        return self._core.render_map()

    def close(self):
        pass


class VectorEnv:
    """n environments stepped together in C++ worker threads (EnvPool's
    manner): step(actions) with actions of shape (n, 2) returns batched
    (obs, rewards, terminated, truncated, infos). A finished environment
    starts its next episode at once (its obs is then the new episode's
    first; infos["final"][i] holds the finished episode's result). Each
    environment draws its pairs and noise from its own seed.

    VectorEnv(scenarios, n, sensors=("mask",), seed=0, jobs=None): the
    scenarios (files, or names of a suite's) are dealt round-robin.
    """

    def __init__(self, scenarios, n, sensors=("mask",), seed=0, jobs=None,
                 reward=default_reward, plugins=None):
        if isinstance(scenarios, (str, _povbench.Suite)) or hasattr(
                scenarios, "__fspath__"):
            scenarios = [scenarios]
        scenarios = list(scenarios)
        if isinstance(scenarios[0], _povbench.Suite):
            suite, names = scenarios[0], [""]
        else:
            suite = load_suite(scenarios, plugins=plugins)
            names = suite.scenarios
        self.num_envs = n
        self.sensors = tuple(sensors)
        self.reward_fn = reward
        self._core = _povbench._VectorEnv(suite, names, n, list(self.sensors),
                                          seed, jobs or 0)
        self._seed = seed
        probe = _povbench._Env(suite, names[0], list(self.sensors))
        self.single_observation_space = _observation_space(
            self.sensors, probe.camera, probe.robot)
        self.single_action_space = _action_space(probe.robot)
        del probe

    def reset(self, seed=None, options=None):
        obs = self._core.reset(seed)
        return obs, {"pair": np.array(self._core.pairs)}

    def step(self, actions):
        obs, before, after, ended, finals = self._core.step(
            np.asarray(actions, np.float64))
        outcomes = [f["outcome"] if f is not None else None for f in finals]
        rewards = np.array([
            self.reward_fn({"progress_m": b - a, "outcome": o,
                            "goal_distance_m": a})
            for b, a, o in zip(before, after, outcomes)], np.float64)
        terminated = np.array([o in _TERMINAL for o in outcomes])
        truncated = np.array([o in _TRUNCATING for o in outcomes])
        infos = {"outcome": outcomes, "final": finals,
                 "pair": np.array(self._core.pairs)}
        return obs, rewards, terminated, truncated, infos

    def close(self):
        pass
