"""Reports (docs/formats.md, povbench.report/1) as Python data and pandas
DataFrames."""

from . import _povbench
# The compact trajectory codec, the scenario geometry's reader and the
# pictures' palette, from the C++ core, never copied here.
from ._povbench import (palette, scenario_geometry, trajectory_from_d2,
                        trajectory_to_d2)

# Nested keys of an episode or summary row that become columns of their own,
# named "<key>.<field>" (compute_ms.p50, ...).
_NESTED = ("compute_ms", "compute_cpu_ms", "outcomes")
# Lists that stay out of the frames (one cell would not hold them well).
_LISTS = ("trajectory", "trajectory_d2", "compute_hist",
          "compute_cpu_hist")


def trajectory_samples(episode):
    """An episode's trajectory as [[t, x, y, yaw, v, omega], ...] (s, m, m,
    rad, m/s, rad/s), from either form a report may hold: the compact
    trajectory_d2 (decoded by the C++ that reads reports,
    report/trajectory_json.h) or the older trajectory; [] when it has
    none."""
    if "trajectory_d2" in episode:
        return trajectory_from_d2(episode["trajectory_d2"])
    return episode.get("trajectory", [])


def _flatten(row):
    flat = {}
    for key, value in row.items():
        if key in _LISTS:
            continue
        if key in _NESTED and isinstance(value, dict):
            for field, inner in value.items():
                flat[f"{key}.{field}"] = inner
        elif isinstance(value, list) and len(value) == 2 and key.endswith("ci95"):
            flat[f"{key}.lo"], flat[f"{key}.hi"] = value
        elif isinstance(value, dict) and key.endswith("ci95"):
            for field, (lo, hi) in value.items():
                flat[f"{key}.{field}.lo"] = lo
                flat[f"{key}.{field}.hi"] = hi
        else:
            flat[key] = value
    return flat


# Column types of the format reference: counts are integers, names and
# outcomes strings, the rest floats (absent values: NaN).
_INTEGER = {"pair", "repeat", "collisions", "actions", "n", "successes",
            "n_common", "pairs", "repeats", "compute_ms.n",
            "compute_cpu_ms.n"}
_STRING = {"scenario", "planner", "outcome", "reason"}


def _frame(rows):
    import pandas as pd
    frame = pd.DataFrame([_flatten(r) for r in rows])
    for column in frame.columns:
        if column in _STRING:
            frame[column] = frame[column].astype("string")
        elif column in _INTEGER or column.startswith("outcomes."):
            frame[column] = frame[column].fillna(0).astype("int64")
        else:
            frame[column] = pd.to_numeric(frame[column], errors="coerce")
    return frame


class Report:
    """A povbench report: context, episodes, summary and comparisons as
    Python data (lists and dicts, keys as in docs/formats.md)."""

    def __init__(self, data, path=None):
        self.data = data
        self.path = path

    @property
    def context(self):
        return self.data.get("context", {})

    @property
    def episodes(self):
        return self.data.get("episodes", [])

    @property
    def summary(self):
        return self.data.get("summary", [])

    @property
    def comparisons(self):
        return self.data.get("comparisons", [])

    def episodes_frame(self):
        """One row per episode; nested timings as compute_ms.p50 and so on."""
        return _frame(self.episodes)

    def summary_frame(self):
        """One row per (scenario, planner) summary row."""
        return _frame(self.summary)

    def __repr__(self):
        where = f" {self.path}" if self.path else ""
        return (f"<povbench.Report{where}: {len(self.episodes)} episodes, "
                f"{len(self.summary)} summary rows>")


def load_report(path):
    """Reads a report with the CLI's checks (InputError when invalid).
    Trajectories, however stored, are episodes' "trajectory" lists of
    [t, x, y, yaw, v, omega]."""
    data = _povbench._read_report(str(path))
    for episode in data.get("episodes", []):
        if "trajectory_d2" in episode:
            episode["trajectory"] = trajectory_samples(episode)
            del episode["trajectory_d2"]
    return Report(data, str(path))
