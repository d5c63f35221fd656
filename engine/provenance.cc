#include "engine/provenance.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include "common/random.h"
#include "povbench/build_info.h"
#include "world/scenario/semantic_classes.h"
#include "world/sensors/sensor_specs.h"
#include <unistd.h>

namespace povbench {

namespace {

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) {
        return line.substr(line.find_first_not_of(' ', colon + 1));
      }
    }
  }
  return "unknown";
}

std::string Host() {
  char name[256] = "";
  if (gethostname(name, sizeof(name) - 1) != 0) {
    return "unknown";
  }
  return name;
}

std::string UtcNow() {
  const std::time_t now =
      std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream out;
  out << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return out.str();
}

// The semantic classes' colours, so that plots draw maps in the colours of
// the renders without a second table of their own.
nlohmann::json ClassColours() {
  nlohmann::json out = nlohmann::json::object();
  for (const SemanticClass& c : SemanticClasses()) {
    out[std::string(c.name)] = {c.rgb[0], c.rgb[1], c.rgb[2]};
  }
  return out;
}

}  // namespace

nlohmann::json SuiteEcho(const Suite& suite) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const SuiteScenario& s : suite.scenarios) {
    scenarios.push_back({{"path", s.path}, {"document", s.document}});
  }
  nlohmann::json planners = nlohmann::json::array();
  for (const PlannerVariant& v : suite.planners) {
    planners.push_back({{"name", v.name},
                        {"type", v.type},
                        {"origin", v.info->origin},
                        {"params", v.values.ToJson(v.info->params)}});
  }
  return {{"name", suite.name},
          {"file", suite.file},
          {"description", suite.description},
          {"seed", suite.seed},
          {"segmentation", ToJson(suite.segmentation)},
          {"odometry", ToJson(suite.odometry)},
          {"perturbation", ToJson(suite.perturbation)},
          {"overrides", suite.overrides},
          {"scenarios", scenarios},
          {"planners", planners}};
}

std::string Fingerprint(const nlohmann::json& echo) {
  // The file path and plugin origins do not change results; the rest does.
  nlohmann::json essential = echo;
  essential.erase("file");
  if (essential.contains("scenarios")) {
    for (auto& s : essential["scenarios"]) {
      s.erase("path");
    }
  }
  if (essential.contains("planners")) {
    for (auto& p : essential["planners"]) {
      p.erase("origin");
    }
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0')
      << HashString(essential.dump());
  return out.str();
}

nlohmann::json BuildContext(const Suite& suite, const std::string& command) {
  const nlohmann::json echo = SuiteEcho(suite);
  nlohmann::json order = {{"scenarios", nlohmann::json::array()},
                          {"planners", nlohmann::json::array()}};
  for (const SuiteScenario& s : suite.scenarios) {
    order["scenarios"].push_back(s.document.value("name", s.path));
  }
  for (const PlannerVariant& v : suite.planners) {
    order["planners"].push_back(v.name);
  }
  return {{"povbench_version", build_info::kVersion},
          {"git_commit", build_info::kGitCommit},
          {"code_fingerprint", build_info::kCodeFingerprint},
          {"date", UtcNow()},
          {"host", Host()},
          {"cpu", CpuModel()},
          {"cores", std::thread::hardware_concurrency()},
          {"compiler", build_info::kCompiler},
          {"build_type", build_info::kBuildType},
          {"box2d_version", build_info::kBox2dVersion},
          {"opencv_version", build_info::kOpencvVersion},
          {"eigen_version", build_info::kEigenVersion},
          {"nlohmann_json_version", build_info::kJsonVersion},
          {"command", command},
          {"run_fingerprint", Fingerprint(echo)},
          {"order", order},
          {"classes", ClassColours()},
          {"suite", echo}};
}

}  // namespace povbench
