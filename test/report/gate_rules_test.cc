// The gate's rule keys (GateRuleKeys, report/gate.h): the one list, which
// the schema and docs/formats.md must list as it does, with its defaults,
// and which the reader takes key by key.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "report/gate.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> TableKeys() {
  std::vector<std::string> keys;
  for (const GateRuleKey& k : GateRuleKeys()) {
    keys.emplace_back(k.key);
  }
  return keys;
}

std::string ReadText(const std::string& relative) {
  std::ifstream in(testing::SourcePath(relative));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GateRuleKeys, TheSchemaListsTheKeysInOrderWithTheirDefaults) {
  // nlohmann's ordered_json keeps the schema's order.
  const auto schema = nlohmann::ordered_json::parse(
      ReadText("docs/schemas/gate-rules.schema.json"));
  std::vector<std::string> listed;
  for (const auto& [key, property] : schema["properties"].items()) {
    listed.push_back(key);
  }
  EXPECT_EQ(listed, TableKeys());
  const GateRules defaults;
  for (const GateRuleKey& k : GateRuleKeys()) {
    const auto& property = schema["properties"][std::string(k.key)];
    if (property.contains("default")) {
      EXPECT_EQ(nlohmann::json::parse(property["default"].dump()),
                k.value(defaults))
          << k.key;
    }
  }
}

TEST(GateRuleKeys, FormatsMdDocumentsEveryKeyInOrder) {
  const std::string doc = ReadText("docs/formats.md");
  const size_t table = doc.find("| key | type | default | fails when |");
  ASSERT_NE(table, std::string::npos);
  std::istringstream lines(doc.substr(table));
  std::vector<std::string> documented;
  std::string line;
  std::getline(lines, line);  // The header,
  std::getline(lines, line);  // its rule,
  while (std::getline(lines, line) && line.rfind("| `", 0) == 0) {
    documented.push_back(line.substr(3, line.find('`', 3) - 3));
  }
  EXPECT_EQ(documented, TableKeys());
}

TEST(GateRuleKeys, TheReaderTakesEveryKeyAndNamesThemForAnUnknownOne) {
  const std::string dir = testing::TempDir("gate-rule-keys");
  const std::string file = dir + "/rules.json";
  std::ofstream(file) << R"({"success_drop": 0.2, "mcnemar_alpha": 0.01,
      "spl_drop": -1, "collisions_increase": 2, "compute_p95_ratio": 3,
      "compute_floor_ms": 1, "compute_clock": "wall",
      "compute_machine_scale": false, "metrics": {"near_miss_s": 0.5}})";
  const GateRules r = ReadGateRules(file);
  EXPECT_EQ(r.success_drop, 0.2);
  EXPECT_EQ(r.mcnemar_alpha, 0.01);
  EXPECT_EQ(r.spl_drop, -1.0);
  EXPECT_EQ(r.collisions_increase, 2);
  EXPECT_EQ(r.compute_p95_ratio, 3.0);
  EXPECT_EQ(r.compute_floor_ms, 1.0);
  EXPECT_EQ(r.compute_clock, "wall");
  EXPECT_FALSE(r.compute_machine_scale);
  EXPECT_EQ(r.metric_limits.at("near_miss_s"), 0.5);

  std::ofstream(file) << R"({"succes_drop": 0.2})";
  try {
    ReadGateRules(file);
    FAIL() << "an unknown key was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "succes_drop");
    std::string known;
    for (const std::string& k : TableKeys()) {
      known += (known.empty() ? "" : ", ") + k;
    }
    EXPECT_THAT(e.problem(), HasSubstr("(known: " + known + ")"));
  }
  std::ofstream(file) << R"({"compute_clock": "sundial"})";
  EXPECT_THROW(ReadGateRules(file), InputError);
  std::ofstream(file) << R"({"collisions_increase": 0.5})";
  EXPECT_THROW(ReadGateRules(file), InputError);
}

}  // namespace
}  // namespace povbench
