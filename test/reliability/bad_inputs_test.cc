// Bad inputs (docs/reliability.md): exit status 2 and one line of
// bounded length naming the file, the place and the problem, before any
// work where it can be known before, and nothing finished lost.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

namespace povbench {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kEnv1 = testing::SourcePath("scenarios/env1.json");

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// One line (a single trailing newline), at most `max` characters.
void ExpectOneBoundedLine(const std::string& err, size_t max = 1200) {
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err.substr(0, 2000);
  EXPECT_LE(err.size(), max);
}

testing::CommandResult Expect2(const std::string& args,
                               const std::string& says) {
  const auto r = testing::RunPovbench(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err.substr(0, 2000);
  EXPECT_THAT(r.err, HasSubstr(says));
  ExpectOneBoundedLine(r.err);
  return r;
}

std::string Nested(size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TEST(BadInputs, DeepNestingIsRefusedByEveryReader) {
  const std::string dir = testing::TempDir("deep");
  Write(dir + "/scenario.json",
        R"({"schema": "povbench.scenario/1", "x": )" + Nested(70000) + "}");
  Write(dir + "/report.json", R"({"schema": "povbench.report/1", "context": )" +
                                  std::string(R"({"x": )") + Nested(70000) +
                                  R"(}, "episodes": []})");
  Write(dir + "/arrays.json", Nested(1000000));
  const std::string says = "nested deeper than 100 levels";
  Expect2("run " + dir + "/scenario.json --out " + dir + "/r.json", says);
  Expect2("run " + dir + "/arrays.json --out " + dir + "/r.json", says);
  Expect2("view " + dir + "/scenario.json --pair 0 --out " + dir + "/v", says);
  Expect2("render scenario " + dir + "/scenario.json --out " + dir + "/s.png",
          says);
  Expect2("table " + dir + "/report.json", says);
  Expect2("merge --out " + dir + "/m.json " + dir + "/report.json", says);
}

TEST(BadInputs, PairCountsAreBoundedBeforeAnyPairIsDrawn) {
  const std::string dir = testing::TempDir("pairs");
  Expect2("run " + kEnv1 + " --pairs 1000000000 --out " + dir + "/r.json",
          "--pairs: must be within [1, 100000]");
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(kEnv1));
  doc["episodes"]["pairs"] = 1e9;
  Write(dir + "/s.json", doc.dump());
  Expect2("run " + dir + "/s.json --out " + dir + "/r.json",
          "episodes.pairs: must be within [1, 100000]");
  doc["episodes"]["pairs"] = 100000;
  doc["episodes"]["repeats"] = 1000;
  Write(dir + "/s.json", doc.dump());
  Expect2("run " + dir + "/s.json --out " + dir + "/r.json",
          "pairs x repeats is more than 1000000");
}

TEST(BadInputs, OutIsNeverAnInputNorADirectory) {
  const std::string dir = testing::TempDir("out");
  fs::copy_file(kEnv1, dir + "/s.json");
  Expect2("run " + dir + "/s.json --pairs 1 --out " + dir + "/s.json",
          "is also an input");
  // The scenario is untouched.
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir + "/s.json"))["schema"],
            "povbench.scenario/1");
  fs::create_directory(dir + "/d");
  Expect2("run " + dir + "/s.json --pairs 1 --out " + dir + "/d",
          "is a directory");
}

TEST(BadInputs, AFullDiskStopsWithOneLineAndNoTemporaryFile) {
  const std::string dir = testing::TempDir("full");
  // A file size limit of 4 KiB stands for a full disk: writes past it fail
  // (EFBIG, with SIGXFSZ ignored) as they would with ENOSPC.
  const std::string command = "sh -c 'trap \"\" XFSZ; ulimit -f 4; exec " +
                              std::string(POVBENCH_BINARY) + " run " + kEnv1 +
                              " --planners dwa-full --pairs 2 --quiet --out " +
                              dir + "/full.json' >/dev/null 2>" + dir +
                              "/err.txt";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(dir + "/err.txt");
  const std::string err((std::istreambuf_iterator<char>(in)), {});
  EXPECT_THAT(err, HasSubstr("full.json: cannot write"));
  ExpectOneBoundedLine(err);
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
    EXPECT_EQ(name.find(".lock"), std::string::npos) << name;
  }
}

TEST(BadInputs, SymlinkLoopsAndDirectoriesAreNamedAsSuch) {
  const std::string dir = testing::TempDir("links");
  fs::create_symlink(dir + "/loop.json", dir + "/loop.json");
  Write(dir + "/suite.json", R"({"schema": "povbench.suite/1", "name": "l",
      "scenarios": ["loop.json"], "planners": [{"type": "dwa"}]})");
  Expect2("run " + dir + "/suite.json --out " + dir + "/r.json",
          "Too many levels of symbolic links");
  fs::create_directory(dir + "/adir");
  Expect2("run " + dir + "/adir --out " + dir + "/r.json",
          "is a directory, not a file");
}

TEST(BadInputs, RenderErrorsAreInputErrors) {
  const std::string dir = testing::TempDir("render");
  const std::string report = dir + "/r.json";
  ASSERT_EQ(testing::RunPovbench("run " + kEnv1 + " --planners dwa-full " +
                                 "--pairs 1 --quiet --out " + report)
                .status,
            0);
  const std::string tick =
      "render tick " + report + " --episode env1:0:dwa-full ";
  Expect2(tick + "--tick -1 --out " + dir + "/t.png", "--tick: must be >= 0");
  Expect2(tick + "--tick 1 --out " + dir + "/t.xyz", "cannot write \".xyz\"");
  Expect2(tick + "--tick 1 --out " + dir, "is a directory");
  // No GStreamer chatter either: the same one line.
  Expect2(
      "render video " + report + " --episode env1:0 --out " + dir + "/v.xyz",
      "cannot write \".xyz\"");
}

TEST(BadInputs, ThresholdsTheCameraCannotSeeRefuseTheRunUpFront) {
  // The paper's camera sees the ground from 0.853 m ahead: a stop at 0.6 m
  // would silently mean the image's edge.
  const std::string dir = testing::TempDir("blind");
  const auto r = Expect2("run " + kEnv1 +
                             " --planners povnav --param "
                             "povnav.lambda_stop=0.6 --out " +
                             dir + "/r.json",
                         "povnav.lambda_stop: on scenario env1: 0.6 m is "
                         "not in view: the camera sees the ground from "
                         "0.853 m ahead");
  EXPECT_FALSE(fs::exists(dir + "/r.json"));
  // A higher camera's blind zone reaches past povnav-no-pareto's 1 m:
  // 0.2 + 0.8 / tan(10 + 27.443 degrees) = 1.2449 m.
  Write(dir + "/suite.json", R"({"schema": "povbench.suite/1", "name": "b",
      "scenarios": [")" + kEnv1 + R"("],
      "planners": [{"name": "povnav-no-pareto", "type": "povnav"}],
      "overrides": {"camera": {"mount_height": 0.8}}})");
  Expect2("run " + dir + "/suite.json --out " + dir + "/r.json",
          "povnav-no-pareto.lambda_stop: on scenario env1: 1 m is not in "
          "view: the camera sees the ground from 1.24 m ahead");
}

TEST(BadInputs, PlannerListsMustNameEachPlannerOnce) {
  const std::string dir = testing::TempDir("planners");
  Expect2("run " + kEnv1 + " --planners povnav,povnav --out " + dir + "/r.json",
          "\"povnav\" is named twice");
  Expect2("run " + kEnv1 + " --planners '' --out " + dir + "/r.json",
          "--planners: expected a comma-separated list");
}

TEST(BadInputs, MergeRefusesConflictsAndOverwritingAnInput) {
  const std::string dir = testing::TempDir("merge");
  const std::string run =
      "run " + kEnv1 + " --planners dwa-full --pairs 2 --quiet --out ";
  ASSERT_EQ(testing::RunPovbench(run + dir + "/a.json --shard 1/2").status, 0);
  ASSERT_EQ(testing::RunPovbench(run + dir + "/b.json --shard 2/2").status, 0);
  nlohmann::json a = nlohmann::json::parse(std::ifstream(dir + "/a.json"));
  a["episodes"][0]["path_length_m"] = 1234.5;
  Write(dir + "/a2.json", a.dump());
  Expect2(
      "merge --out " + dir + "/m.json " + dir + "/a.json " + dir + "/a2.json",
      "differs from its copy in");
  Expect2(
      "merge --out " + dir + "/m.json " + dir + "/a.json " + dir + "/a.json",
      "is given twice");
  Expect2(
      "merge --out " + dir + "/a.json " + dir + "/a.json " + dir + "/b.json",
      "is also an input");
  // An identical copy of an episode (overlapping shards) merges once.
  fs::copy_file(dir + "/a.json", dir + "/a_copy.json");
  const auto ok = testing::RunPovbench("merge --out " + dir + "/m.json " + dir +
                                       "/a.json " + dir + "/a_copy.json " +
                                       dir + "/b.json");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ReadReport(dir + "/m.json").episodes.size(), 2u);
}

TEST(BadInputs, ResumeRefusesAnotherShard) {
  const std::string dir = testing::TempDir("resume-shard");
  const std::string run = "run " + kEnv1 +
                          " --planners dwa-full --pairs 2 --quiet --out " +
                          dir + "/r.json";
  ASSERT_EQ(testing::RunPovbench(run + " --shard 1/2").status, 0);
  Expect2(run + " --shard 2/2 --resume", "holds shard 1/2, not 2/2");
}

TEST(BadInputs, ASecondRunOnTheSameOutIsRefusedNamingTheHolder) {
  const std::string dir = testing::TempDir("lock");
  const std::string out = dir + "/r.json";
  // Hold the lock as a run would (flock on R.json.lock, naming its holder).
  const int fd = ::open((out + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const std::string holder = "pid 4242 on host since now: povbench run x";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()),
            static_cast<ssize_t>(holder.size()));
  Expect2("run " + kEnv1 + " --planners dwa-full --pairs 1 --out " + out,
          "is being written by another run (" + holder + ")");
  ::close(fd);
  const auto r =
      testing::RunPovbench("run " + kEnv1 + " --planners dwa-full --pairs 1 " +
                           "--quiet --out " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out + ".lock"));  // Removed at the end.
}

TEST(BadInputs, APluginWithANullPlannerListIsRefused) {
  Expect2(std::string("planners --plugin ") + POVBENCH_NULL_LIST_PLUGIN_PATH,
          "returned no list (NULL) for 5 planners");
}

TEST(BadInputs, FileSizeDuplicateKeysAndLongValuesAreBounded) {
  const std::string dir = testing::TempDir("sizes");
  {
    std::ofstream big(dir + "/big.json");
    big << R"({"schema": "povbench.scenario/1", "description": ")";
    big << std::string(size_t{65} << 20, 'x') << "\"}";
  }
  Expect2("run " + dir + "/big.json --out " + dir + "/r.json",
          "larger than the limit of 64 MiB");
  fs::remove(dir + "/big.json");
  Write(dir + "/dup.json",
        R"({"schema": "povbench.scenario/1", "name": "a", "name": "b"})");
  Expect2("view " + dir + "/dup.json --pair 0 --out " + dir + "/v",
          "line 1, column 48: duplicate key \"name\"");
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(kEnv1));
  doc["arena"]["size"] = std::vector<int>(1000000, 1);
  Write(dir + "/long.json", doc.dump());
  const auto r = Expect2("run " + dir + "/long.json --out " + dir + "/r.json",
                         "arena.size: expected a pair [x, y], found [1,1,");
  EXPECT_THAT(r.err, HasSubstr("characters ...]"));
}

}  // namespace
}  // namespace povbench
