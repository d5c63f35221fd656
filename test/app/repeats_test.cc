// Repeats: K perturbed trials of every pair, the same whatever the jobs,
// shards or order, and exactly the plain run when K = 1.
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

const std::string kTiny =
    testing::SourcePath("test/report/data/tiny_suite.json");

Report RunTiny(const std::string& out, const std::string& extra) {
  const auto r = testing::RunPovbench("run " + kTiny + " --quiet --out " + out +
                                      " --planners povnav,i-dwa " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return ReadReport(out);
}

TEST(Repeats, TrialsAreTheSameWhateverTheJobsAndShards) {
  const std::string dir = testing::TempDir("repeats_jobs");
  const Report one = RunTiny(dir + "/one.json", "--repeats 3 --jobs 1");
  const Report two = RunTiny(dir + "/two.json", "--repeats 3 --jobs 2");
  // 2 scenarios x 2 pairs x 3 trials x 2 planners.
  ASSERT_EQ(one.episodes.size(), 24u);
  EXPECT_EQ(testing::DeterministicEpisodes(one),
            testing::DeterministicEpisodes(two));
  std::string parts;
  for (int i = 1; i <= 2; ++i) {
    const std::string part = dir + "/part" + std::to_string(i) + ".json";
    RunTiny(part, "--repeats 3 --jobs 1 --shard " + std::to_string(i) + "/2");
    parts += " " + part;
  }
  const auto merged =
      testing::RunPovbench("merge --out " + dir + "/merged.json" + parts);
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(testing::DeterministicEpisodes(ReadReport(dir + "/merged.json")),
            testing::DeterministicEpisodes(one));
}

TEST(Repeats, OneRepeatIsThePlainRun) {
  const std::string dir = testing::TempDir("repeats_one");
  const Report plain = RunTiny(dir + "/plain.json", "--jobs 2");
  const Report one = RunTiny(dir + "/one.json", "--jobs 2 --repeats 1");
  EXPECT_EQ(testing::DeterministicEpisodes(plain),
            testing::DeterministicEpisodes(one));
  for (const EpisodeResult& e : plain.episodes) {
    EXPECT_EQ(e.repeat, 0);
  }
}

// The trials of a pair start from other poses, so they drive other paths;
// another perturbation seed gives other trials, the same seed the same.
TEST(Repeats, TrialsArePerturbedAndKeyedByThePerturbationSeed) {
  const std::string dir = testing::TempDir("repeats_seed");
  const Report a = RunTiny(dir + "/a.json", "--repeats 3 --jobs 2");
  const Report again = RunTiny(dir + "/again.json", "--repeats 3 --jobs 2");
  const Report b =
      RunTiny(dir + "/b.json", "--repeats 3 --jobs 2 --perturbation-seed 7");
  EXPECT_EQ(testing::DeterministicEpisodes(a),
            testing::DeterministicEpisodes(again));
  std::map<std::string, std::set<double>> paths;  // By pair and planner.
  std::set<int> repeats;
  for (const EpisodeResult& e : a.episodes) {
    paths[PairKey(e) + e.planner].insert(e.path_length_m);
    repeats.insert(e.repeat);
  }
  EXPECT_EQ(repeats, (std::set<int>{0, 1, 2}));
  for (const auto& [key, lengths] : paths) {
    EXPECT_EQ(lengths.size(), 3u) << key << ": trials drove the same path";
  }
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  int differ = 0;
  for (size_t i = 0; i < a.episodes.size(); ++i) {
    differ += a.episodes[i].path_length_m != b.episodes[i].path_length_m;
  }
  EXPECT_EQ(differ, static_cast<int>(a.episodes.size()));
  // The summary counts pairs and trials.
  ASSERT_FALSE(a.summary.empty());
  EXPECT_EQ(a.summary[0].pairs, 2);
  EXPECT_EQ(a.summary[0].repeats, 3);
  EXPECT_EQ(a.summary[0].n, 6);
}

TEST(Repeats, BadCountsAreOneClearLine) {
  const std::string dir = testing::TempDir("repeats_bad");
  const auto zero = testing::RunPovbench(
      "run " + kTiny + " --repeats 0 --out " + dir + "/r.json");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("--repeats: must be within [1, 1000]"),
            std::string::npos)
      << zero.err;
}

}  // namespace
}  // namespace povbench
