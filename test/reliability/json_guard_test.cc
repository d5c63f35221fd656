// The JSON structure check and the bounded error line, against inputs
// whose answers are counted by hand.
#include "common/json_guard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/json_node.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

TEST(JsonGuard, AcceptsNestingUpToTheLimit) {
  const std::string at_limit =
      std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_FALSE(FindJsonStructureProblem(at_limit));
  const auto deeper = FindJsonStructureProblem("[" + at_limit + "]");
  ASSERT_TRUE(deeper);
  EXPECT_EQ(deeper->byte, kMaxJsonDepth);  // The 101st bracket.
  EXPECT_THAT(deeper->problem, HasSubstr("nested deeper than 100 levels"));
}

TEST(JsonGuard, FindsADuplicateKeyAtItsSecondSpelling) {
  //                 0123456789012345678901234
  const std::string text = R"({"a": 1, "b": {"a": 2}, "a": 3})";
  const auto problem = FindJsonStructureProblem(text);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->byte, 24u);  // The third "a", at the top level again.
  EXPECT_THAT(problem->problem, HasSubstr("duplicate key \"a\""));
}

TEST(JsonGuard, IgnoresBracketsAndKeysInsideStringsAndArrays) {
  EXPECT_FALSE(FindJsonStructureProblem(
      R"({"a": "[[[{\"a\": 1, \"a\": 2}", "b": ["a", "a"], "c": {"a": 1}})"));
}

TEST(JsonGuard, ParseErrorNamesLineAndColumn) {
  try {
    ParseJsonText("{\n  \"k\": 1,\n  \"k\": 2\n}", "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "f.json: line 3, column 3: duplicate key \"k\" (an object "
                 "names each key once)");
  }
}

TEST(InputErrorLine, IsCutInTheMiddleAndKeptOnOneLine) {
  const InputError e("f.json", "x", std::string(1000, 'a') + "\n" + "tail");
  const std::string line = e.what();
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_LT(line.size(), 500u);
  EXPECT_THAT(line, HasSubstr("[... 605 characters ...]"));  // 1005 - 400.
  EXPECT_THAT(line, HasSubstr("a tail"));
}

}  // namespace
}  // namespace povbench
