#include "planners/registry/plugin_loader.h"

#include <cmath>
#include <cstring>
#include <memory>

#include "common/input_error.h"
#include "common/utf8.h"
#include "planners/api/plugin_abi.h"
#include "planners/registry/plugin_metadata.h"
#include <dlfcn.h>

namespace povbench {

namespace {

using Library = std::shared_ptr<void>;

// A message a plugin wrote into `buffer`: at most `size` bytes even when
// it left no terminator, as well-formed UTF-8 (a report and a terminal
// take it as it is).
std::string PluginMessage(const char* buffer, size_t size) {
  return SanitizedUtf8(std::string_view(buffer, strnlen(buffer, size)));
}

// Adapts one C plugin planner instance to the Planner interface.
class PluginPlanner : public Planner {
 public:
  PluginPlanner(Library library, const PovbenchPlannerInfo* info, void* state,
                const PlannerContext& context)
      : library_(std::move(library)),
        info_(info),
        state_(state),
        context_(context) {}
  ~PluginPlanner() override { info_->destroy(state_); }

  PlannerNeeds needs() const override {
    PlannerNeeds n;
    n.labels = info_->needs & POVBENCH_NEEDS_LABELS;
    n.mask = info_->needs & POVBENCH_NEEDS_MASK;
    n.depth = info_->needs & POVBENCH_NEEDS_DEPTH;
    return n;
  }

  Action Act(const Observation& o, PlannerTrace* /*trace*/) override {
    const CameraModel& cam = context_.camera;
    PovbenchObservation c{};
    c.time = o.time;
    c.dt = o.dt;
    c.width = cam.width();
    c.height = cam.height();
    if (!o.labels.empty()) {
      c.labels = o.labels.ptr<uint8_t>();
      c.labels_stride = o.labels.step;
    }
    if (!o.mask.empty()) {
      c.mask = o.mask.ptr<uint8_t>();
      c.mask_stride = o.mask.step;
    }
    if (!o.depth.empty()) {
      c.depth = o.depth.ptr<float>();
      c.depth_stride = o.depth.step;
    }
    c.fx = cam.fx();
    c.fy = cam.fy();
    c.cx = cam.cx();
    c.cy = cam.cy();
    c.mount_height = cam.mount_height();
    c.mount_forward = cam.mount_forward();
    c.pitch = cam.pitch();
    c.depth_range = cam.depth_range();
    c.goal_x = o.goal_body.x();
    c.goal_y = o.goal_body.y();
    c.goal_tolerance = o.goal_tolerance;
    c.v = o.v;
    c.omega = o.omega;
    c.footprint_length = o.robot.footprint.x();
    c.footprint_width = o.robot.footprint.y();
    c.v_max = o.robot.v_max;
    c.omega_max = o.robot.omega_max;
    c.a_max = o.robot.a_max;
    c.alpha_max = o.robot.alpha_max;
    PovbenchAction action{0.0, 0.0};
    char error[512] = "";
    if (info_->act(state_, &c, &action, error, sizeof(error)) != 0) {
      throw std::runtime_error(std::string(info_->type) + ": " +
                               PluginMessage(error, sizeof(error)));
    }
    return {action.v, action.omega};
  }

 private:
  Library library_;
  const PovbenchPlannerInfo* info_;
  void* state_;
  PlannerContext context_;
};

template <typename Fn>
Fn Symbol(void* handle, const char* name, const std::string& path) {
  dlerror();
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    throw InputError(path, name, "the plugin does not export this entry point");
  }
  return reinterpret_cast<Fn>(symbol);
}

}  // namespace

std::vector<PlannerInfo> LoadPluginPlanners(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InputError(
        path, "",
        std::string("cannot load plugin: ") + (why ? why : "unknown error"));
  }
  Library library(handle, [](void* h) { dlclose(h); });
  const auto version = Symbol<PovbenchAbiVersionFn>(
      handle, "povbench_plugin_abi_version", path)();
  if (version != POVBENCH_PLUGIN_ABI_VERSION) {
    throw InputError(path, "povbench_plugin_abi_version",
                     "plugin ABI version " + std::to_string(version) +
                         ", but this povbench speaks version " +
                         std::to_string(POVBENCH_PLUGIN_ABI_VERSION) +
                         "; rebuild the plugin against this povbench's "
                         "povbench/plugin_abi.h");
  }
  size_t count = 0;
  const PovbenchPlannerInfo* infos = Symbol<PovbenchPlannersFn>(
      handle, "povbench_plugin_planners", path)(&count);
  // A plugin that lies about its list must not crash the loader.
  CheckPluginMetadata(infos, count, path);
  std::vector<PlannerInfo> out;
  for (size_t i = 0; i < count; ++i) {
    const PovbenchPlannerInfo* c = &infos[i];
    PlannerInfo info;
    info.type = c->type;
    info.description = c->description ? c->description : "";
    info.origin = path;
    info.default_variants = {{info.type}};
    for (size_t k = 0; k < c->param_count; ++k) {
      const PovbenchParam& p = c->params[k];
      info.params.push_back(ParamSpec::Number(p.name, p.default_value,
                                              p.min_value, p.max_value,
                                              p.doc ? p.doc : ""));
    }
    const std::vector<ParamSpec> specs = info.params;
    info.create =
        [library, c, specs](
            const ParamValues& values,
            const PlannerContext& context) -> std::unique_ptr<Planner> {
      std::vector<double> numbers;
      for (const ParamSpec& s : specs) {
        numbers.push_back(values.Number(s.name));
      }
      char error[512] = "";
      void* state = c->create(numbers.data(), error, sizeof(error));
      if (state == nullptr) {
        throw std::runtime_error(std::string(c->type) + ": create failed: " +
                                 PluginMessage(error, sizeof(error)));
      }
      return std::make_unique<PluginPlanner>(library, c, state, context);
    };
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace povbench
