// povbench from Python: registries, suites, runs, single episodes and
// reports. The C++ work runs with the GIL released; Python planners take it
// for their calls only.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "common/input_error.h"
#include "common/json_node.h"
#include "engine/episode.h"
#include "engine/prepared_scenario.h"
#include "engine/runner.h"
#include "engine/suite_changes.h"
#include "python/loaded_suite.h"
#include "python/python_planner.h"
#include "report/report.h"
#include "world/sensors/sensor_specs.h"
#include <pybind11/stl.h>

namespace povbench {

namespace py = pybind11;

std::shared_ptr<const PlannerRegistry> MakeRegistry(
    const py::list& python_planners, const std::vector<std::string>& plugins) {
  auto registry =
      std::make_shared<PlannerRegistry>(PlannerRegistry::WithBuiltins());
  for (const std::string& plugin : plugins) {
    registry->LoadPlugin(plugin);
  }
  for (const py::handle cls : python_planners) {
    const py::object c = py::reinterpret_borrow<py::object>(cls);
    const std::string origin =
        "python:" + py::str(c.attr("__module__")).cast<std::string>() + ":" +
        py::str(c.attr("__qualname__")).cast<std::string>();
    PlannerInfo info = PythonPlannerInfo(c, origin);
    if (registry->Find(info.type) != nullptr) {
      throw InputError(
          origin, "name",
          "planner type \"" + info.type + "\" is already registered");
    }
    registry->Add(std::move(info));
  }
  return registry;
}

LoadedSuite LoadSuites(const std::vector<std::string>& files,
                       std::shared_ptr<const PlannerRegistry> registry) {
  if (files.empty()) {
    throw InputError("povbench.load_suite", "files", "no file given");
  }
  std::vector<Suite> suites;
  for (const std::string& f : files) {
    suites.push_back(LoadSuiteOrScenario(f, *registry));
  }
  return {std::move(registry), CombineSuites(std::move(suites))};
}

namespace {

std::vector<std::string> Files(const py::object& files) {
  if (py::isinstance<py::str>(files)) {
    return {files.cast<std::string>()};
  }
  std::vector<std::string> out;
  for (const py::handle f : files) {
    out.push_back(py::str(f));  // str or pathlib.Path
  }
  return out;
}

nlohmann::json ToJsonValue(const py::handle& value) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  return nlohmann::json::parse(dumps(value).cast<std::string>());
}

py::object FromJson(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

// The run's changes, named as the keyword arguments of povbench.run.
SuiteChanges ReadChanges(const py::dict& o) {
  SuiteChanges changes;
  changes.source = {"povbench.run", "planners", "params"};
  if (o.contains("planners") && !o["planners"].is_none()) {
    changes.planners = o["planners"].cast<std::vector<std::string>>();
  }
  auto positive = [&](const char* key, int lo, int hi) {
    if (!o.contains(key) || o[key].is_none()) {
      return 0;
    }
    const int value = o[key].cast<int>();
    if (value < lo || value > hi) {
      throw InputError("povbench.run", key,
                       "must be within [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
    }
    return value;
  };
  changes.pairs = positive("pairs", 1, 1 << 30);
  changes.repeats = positive("repeats", 1, 1000);
  if (o.contains("seed") && !o["seed"].is_none()) {
    changes.seed = static_cast<uint64_t>(positive("seed", 0, 1 << 30));
  }
  if (o.contains("perturbation_seed") && !o["perturbation_seed"].is_none()) {
    changes.perturbation_seed =
        static_cast<uint64_t>(positive("perturbation_seed", 0, 1 << 30));
  }
  if (o.contains("segmentation") && !o["segmentation"].is_none()) {
    changes.segmentation = ParseSegmentationSpec(
        o["segmentation"].cast<std::string>(), "segmentation");
  }
  changes.record_trajectories =
      o.contains("trajectories") && o["trajectories"].cast<bool>();
  return changes;
}

// Odometry as a suite's "odometry" object (docs/formats.md).
void ApplyOdometry(const py::dict& o, Suite* suite) {
  if (o.contains("odometry") && !o["odometry"].is_none()) {
    const nlohmann::json j = ToJsonValue(o["odometry"]);
    suite->odometry = ParseOdometry(JsonNode(j, "povbench.run", "odometry"));
  }
}

RunOptions ReadOptions(const py::dict& o) {
  RunOptions options;
  options.out = o["out"].cast<std::string>();
  options.jobs =
      o.contains("jobs") && !o["jobs"].is_none() ? o["jobs"].cast<int>() : 0;
  if (options.jobs < 0) {
    throw InputError("povbench.run", "jobs", "must be >= 1");
  }
  if (o.contains("shard") && !o["shard"].is_none()) {
    const auto [i, n] = o["shard"].cast<std::pair<int, int>>();
    if (n < 1 || i < 1 || i > n) {
      throw InputError("povbench.run", "shard",
                       "expected (i, N) with 1 <= i <= N");
    }
    options.shard = i - 1;
    options.shards = n;
  }
  options.resume = o.contains("resume") && o["resume"].cast<bool>();
  options.command = o["command"].cast<std::string>();
  return options;
}

py::dict ProgressDict(const RunProgress& p) {
  py::dict d;
  d["planned"] = p.planned;
  d["done"] = p.done;
  d["resumed"] = p.resumed;
  d["successes"] = p.successes;
  d["finished"] = p.finished;
  d["interrupted"] = p.interrupted;
  return d;
}

// Runs `work(cancel)` on a thread of its own while this (Python's main)
// thread waits without the GIL, looking for Ctrl-C every 50 ms: a
// KeyboardInterrupt sets `cancel` (a run then writes what finished, as the
// CLI does) and is raised once the work has returned. Python planners thus
// never run on the main thread, where the interrupt would be raised inside
// their act().
void RunInterruptibly(
    const std::function<void(const std::atomic<bool>& cancel)>& work) {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr error;
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::thread runner([&] {
      try {
        work(cancel);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50),
                              [&] { return done; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (!interrupt && PyErr_CheckSignals() != 0) {
          interrupt.emplace();  // Takes the KeyboardInterrupt.
          cancel.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    runner.join();
  }
  if (error) {
    std::rethrow_exception(error);
  }
  if (interrupt) {
    throw std::move(*interrupt);
  }
}

py::dict RunPython(const LoadedSuite& loaded, const py::dict& o) {
  Suite suite = loaded.suite;
  try {
    ApplyChanges(ReadChanges(o), &suite);
  } catch (const InputError& e) {
    // Named as the CLI's options there: here, povbench.run's keywords.
    std::string place = e.place();
    if (place.rfind("--", 0) == 0) {
      place = place.substr(2);
      std::replace(place.begin(), place.end(), '-', '_');
    }
    throw InputError("povbench.run", place, e.problem());
  }
  ApplyOdometry(o, &suite);
  RunOptions options = ReadOptions(o);
  if (o.contains("progress") && !o["progress"].is_none()) {
    auto callback = std::make_shared<py::object>(o["progress"]);
    options.on_progress = [callback](const RunProgress& p) {
      py::gil_scoped_acquire gil;
      try {
        (*callback)(ProgressDict(p));
      } catch (py::error_already_set& e) {
        e.discard_as_unraisable("povbench.run progress callback");
      }
    };
  }
  RunResult r;
  RunInterruptibly([&](const std::atomic<bool>& cancel) {
    r = RunSuite(suite, options, cancel);
  });
  options.on_progress = nullptr;
  py::dict out;
  out["report"] = FromJson(ToJson(r.report));
  out["ran"] = r.ran;
  out["skipped"] = r.skipped;
  out["planned"] = r.planned;
  out["interrupted"] = r.interrupted;
  out["wall_s"] = r.wall_s;
  out["simulated_s"] = r.simulated_s;
  return out;
}

// One episode of the suite: scenario `scenario` (a name), pair index into
// its drawn pairs, trial `repeat`, variant `planner` (a name).
py::object RunOneEpisode(const LoadedSuite& loaded, const std::string& scenario,
                         int pair, const std::string& planner, int repeat) {
  const Suite& suite = loaded.suite;
  const PlannerVariant* variant = nullptr;
  std::string known;
  for (const PlannerVariant& v : suite.planners) {
    variant = v.name == planner ? &v : variant;
    known += (known.empty() ? "" : ", ") + v.name;
  }
  if (variant == nullptr) {
    throw InputError(
        suite.file, "planner",
        "no variant \"" + planner + "\" (the suite has " + known + ")");
  }
  EpisodeResult result;
  RunInterruptibly([&](const std::atomic<bool>& cancel) {
    std::optional<PreparedScenario> ps;
    for (const SuiteScenario& s : suite.scenarios) {
      PreparedScenario p = PrepareScenario(s, suite.seed);
      if (p.scenario.name == scenario || scenario.empty()) {
        ps.emplace(std::move(p));
        break;
      }
    }
    if (!ps) {
      throw InputError(suite.file, "scenario",
                       "no scenario named \"" + scenario + "\"");
    }
    if (pair < 0 || pair >= static_cast<int>(ps->pairs.size()) || repeat < 0 ||
        repeat >= ps->scenario.episodes.repeats) {
      throw InputError(suite.file, "pair",
                       "no pair " + std::to_string(pair) + " trial " +
                           std::to_string(repeat) + " (the scenario has " +
                           std::to_string(ps->pairs.size()) + " pairs, " +
                           std::to_string(ps->scenario.episodes.repeats) +
                           " trials each)");
    }
    EpisodeSetup setup = MakeEpisodeSetup(suite, *ps, pair, repeat, *variant);
    setup.cancel = &cancel;
    try {
      std::unique_ptr<Planner> p = variant->info->create(
          variant->values, MakePlannerContext(ps->scenario));
      result = RunEpisode(setup, *p);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      result = UnstartedEpisode(setup);
      result.outcome = Outcome::kPlannerError;
      result.reason = std::string("the planner could not be made: ") + e.what();
    }
  });
  return FromJson(ToJson(result));
}

py::list PlannerList(const PlannerRegistry& registry) {
  py::list out;
  for (const PlannerInfo& info : registry.planners()) {
    py::list params;
    for (const ParamSpec& p : info.params) {
      py::dict d;
      d["name"] = p.name;
      d["default"] = p.DefaultText();
      d["range"] = p.RangeText();
      d["doc"] = p.doc;
      params.append(d);
    }
    py::dict d;
    d["type"] = info.type;
    d["origin"] = info.origin;
    d["description"] = info.description;
    d["params"] = params;
    out.append(d);
  }
  return out;
}

}  // namespace

void BindRun(py::module_& m) {
  py::class_<LoadedSuite>(m, "Suite", "A suite read with the CLI's checks")
      .def_property_readonly("name",
                             [](const LoadedSuite& s) { return s.suite.name; })
      .def_property_readonly("file",
                             [](const LoadedSuite& s) { return s.suite.file; })
      .def_property_readonly("seed",
                             [](const LoadedSuite& s) { return s.suite.seed; })
      .def_property_readonly(
          "scenarios",
          [](const LoadedSuite& s) {
            std::vector<std::string> names;
            for (const auto& sc : s.suite.scenarios) {
              names.push_back(sc.document.value("name", sc.path));
            }
            return names;
          })
      .def_property_readonly("planners",
                             [](const LoadedSuite& s) {
                               std::vector<std::string> names;
                               for (const auto& v : s.suite.planners) {
                                 names.push_back(v.name);
                               }
                               return names;
                             })
      .def("__repr__", [](const LoadedSuite& s) {
        return "<povbench.Suite " + s.suite.name + ": " +
               std::to_string(s.suite.scenarios.size()) + " scenarios, " +
               std::to_string(s.suite.planners.size()) + " planners>";
      });
  m.def(
      "_load_suite",
      [](const py::object& files, const py::list& python_planners,
         const std::vector<std::string>& plugins) {
        return LoadSuites(Files(files), MakeRegistry(python_planners, plugins));
      },
      py::arg("files"), py::arg("python_planners"), py::arg("plugins"));
  m.def("_run", &RunPython, py::arg("suite"), py::arg("options"));
  m.def("_run_episode", &RunOneEpisode, py::arg("suite"), py::arg("scenario"),
        py::arg("pair"), py::arg("planner"), py::arg("repeat"));
  m.def(
      "_planners",
      [](const py::list& python_planners,
         const std::vector<std::string>& plugins) {
        return PlannerList(*MakeRegistry(python_planners, plugins));
      },
      py::arg("python_planners"), py::arg("plugins"));
  m.def(
      "_read_report",
      [](const std::string& path) {
        return FromJson(ToJson(ReadReport(path)));
      },
      py::arg("path"));
}

}  // namespace povbench
