// Help for every command: `povbench help CMD`, `CMD --help`, `CMD -h`, each
// option with its default; usage errors point at the help.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/commands.h"
#include "report/gate.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Every command of the one table (app/commands.cc).
const std::vector<std::string> kCommands = CommandNames();

TEST(Help, TheTableHasEveryCommand) {
  // The twelve commands of docs/ and the README; a new one adds a line.
  EXPECT_EQ(kCommands,
            (std::vector<std::string>{
                "export", "gate", "html", "import", "import-barn", "merge",
                "planners", "power", "render", "run", "table", "view"}));
}

TEST(Help, EveryCommandHasHelpByAllThreeSpellings) {
  for (const std::string& command : kCommands) {
    const auto help = testing::RunPovbench("help " + command);
    ASSERT_EQ(help.status, 0) << command << ": " << help.err;
    EXPECT_THAT(help.out, HasSubstr("usage: povbench " + command)) << command;
    EXPECT_THAT(help.out, HasSubstr("--help, -h")) << command;
    // --help and -h print the same, whatever else is on the line (import
    // used to say "--out is required", run to read -h as a file).
    EXPECT_EQ(testing::RunPovbench(command + " --help").out, help.out);
    EXPECT_EQ(testing::RunPovbench(command + " x.json -h").out, help.out);
  }
}

TEST(Help, TopLevelHelpListsEveryCommand) {
  for (const std::string spelling : {"help", "--help", "-h"}) {
    const auto r = testing::RunPovbench(spelling);
    ASSERT_EQ(r.status, 0) << spelling;
    for (const std::string& command : kCommands) {
      EXPECT_THAT(r.out, HasSubstr("\n  " + command + " ")) << spelling;
    }
  }
}

// The text with every run of spaces and newlines as one space (help wraps).
std::string Flat(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = c == ' ' || c == '\n';
    if (!space || (!out.empty() && out.back() != ' ')) {
      out += space ? ' ' : c;
    }
  }
  return out;
}

TEST(Help, RenderListsScaleCropFpsAndTheFormats) {
  const std::string help = Flat(testing::RunPovbench("help render").out);
  EXPECT_THAT(help, HasSubstr("--scale PX pixels per metre of the map"));
  EXPECT_THAT(help, HasSubstr("(default: 20)"));
  EXPECT_THAT(help, HasSubstr("--crop draw only the part of the arena"));
  EXPECT_THAT(help, HasSubstr("--fps N video frames per second"));
  EXPECT_THAT(help, HasSubstr("(default: the control rate, 10: real time)"));
  EXPECT_THAT(help, HasSubstr("--tick T"));
  EXPECT_THAT(help, HasSubstr("--quiet no progress on stderr"));
  EXPECT_THAT(help, HasSubstr("(.png, .jpg, .svg, .pdf)"));
  EXPECT_THAT(help, HasSubstr("--out FILE.png|.svg|.pdf"));
}

// The page's p-value adjustment: its values, its default, where the page
// is documented.
TEST(Help, HtmlListsTheAdjustmentWithItsDefault) {
  const std::string help = Flat(testing::RunPovbench("help html").out);
  EXPECT_THAT(help, HasSubstr("[--adjust holm|none]"));
  EXPECT_THAT(help, HasSubstr("--adjust holm|none the paired tests' p values: "
                              "Holm-adjusted"));
  EXPECT_THAT(help, HasSubstr("the page says which (default: holm)"));
  EXPECT_THAT(help, HasSubstr("docs/results-page.md"));
}

TEST(Help, RunListsEveryOptionItAccepts) {
  const auto help = testing::RunPovbench("help run");
  // The options run's parser knows (its unknown-option error lists them):
  // each must be in the help.
  const auto bad = testing::RunPovbench("run --no-such-option");
  EXPECT_EQ(bad.status, 2);
  const std::string known = bad.err.substr(bad.err.find("known: ") + 7);
  size_t start = 0;
  int count = 0;
  while ((start = known.find("--", start)) != std::string::npos) {
    const size_t end = known.find_first_of(",)", start);
    const std::string option = known.substr(start, end - start);
    EXPECT_THAT(help.out, HasSubstr("  " + option + " ")) << option;
    start = end;
    ++count;
  }
  EXPECT_EQ(count,
            16);  // run declares 16 options, --python and --isolate among them.
  EXPECT_THAT(help.out, HasSubstr("(default: reports/latest.json)"));
}

// A wrong form quotes the command's own usage lines (its declaration is
// the only place they are written), and points at the help.
TEST(Help, UsageErrorsQuoteTheDeclaredUsage) {
  for (const std::string& command : kCommands) {
    if (command == "planners") {
      continue;  // Takes no arguments: nothing is a wrong form.
    }
    const auto r = testing::RunPovbench(command);
    ASSERT_EQ(r.status, 2) << command << ": " << r.err;
    const CommandSpec* spec = FindCommandSpec(command);
    ASSERT_NE(spec, nullptr);
    EXPECT_THAT(Flat(r.err),
                HasSubstr(Flat("usage: povbench " + spec->usage.front())))
        << command;
    EXPECT_THAT(r.err, HasSubstr("see `povbench help " + command + "`"));
  }
}

// Each declared default is shown in the help as the value parsing takes.
TEST(Help, DeclaredDefaultsAreWhatHelpShows) {
  for (const std::string& command : kCommands) {
    const std::string help = Flat(testing::RunPovbench("help " + command).out);
    for (const OptionSpec& o : FindCommandSpec(command)->options) {
      if (!o.default_value.empty() && o.default_text.empty()) {
        EXPECT_THAT(help, HasSubstr("(default: " + o.default_value + ")"))
            << command << " --" << o.name;
      }
    }
  }
}

// The gate's help lists the rules file's keys from the reader's table.
TEST(Help, GateHelpNamesEveryRuleKey) {
  const auto help = testing::RunPovbench("help gate");
  ASSERT_EQ(help.status, 0) << help.err;
  for (const GateRuleKey& k : GateRuleKeys()) {
    EXPECT_THAT(help.out, HasSubstr(std::string(k.key))) << k.key;
  }
}

TEST(Help, UsageErrorsPointAtTheHelp) {
  const auto unknown = testing::RunPovbench("table --bogus 1 r.json");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("see `povbench help table`"));
  const auto missing = testing::RunPovbench("gate r.json");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("see `povbench help gate`"));
  const auto command = testing::RunPovbench("help no-such-command");
  EXPECT_EQ(command.status, 2);
  EXPECT_THAT(command.err, HasSubstr("unknown command"));
  EXPECT_THAT(command.out, Not(HasSubstr("usage")));
}

}  // namespace
}  // namespace povbench
