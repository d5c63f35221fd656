#include <iostream>
#include <sstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/did_you_mean.h"
#include "common/fixed_text.h"
#include "common/input_error.h"
#include "report/power.h"

namespace povbench {

namespace {

// The number of `--name` when given, else `fallback`; it must lie in
// (lo, hi) or, with `hi_closed`, (lo, hi]; absent, the declared default.
double Setting(const CliArgs& args, const std::string& name, double lo,
               double hi, bool hi_closed = false) {
  const double x = args.GetNumber(name);
  if (!(x > lo && (x < hi || (hi_closed && x == hi)))) {
    args.Fail("--" + name, "must be in (" + Fixed(lo, 0) + ", " + Fixed(hi, 0) +
                               (hi_closed ? "]" : ")") + " (got " +
                               *args.Value(name) + ")");
  }
  return x;
}

PowerOptions ParseOptions(const CliArgs& args) {
  PowerOptions options;
  options.alpha = Setting(args, "alpha", 0.0, 1.0);
  options.power = Setting(args, "power", 0.0, 1.0);
  if (options.power <= options.alpha / 2.0) {
    // Then z_{1-alpha/2} + z_power <= 0: no pair count means anything.
    std::ostringstream half;
    half << options.alpha / 2.0;
    args.Fail("--power", "must be more than alpha / 2 = " + half.str() +
                             " (got " + *args.Value("power") + ")");
  }
  if (args.Has("effect")) {
    options.effect = Setting(args, "effect", 0.0, 1.0, true);
  }
  return options;
}

PowerFormat ParsePowerFormat(const CliArgs& args) {
  const std::string text = args.Get("format");
  if (text == "md" || text == "markdown") {
    return PowerFormat::kMarkdown;
  }
  if (text == "csv") {
    return PowerFormat::kCsv;
  }
  if (text == "json") {
    return PowerFormat::kJson;
  }
  args.Fail("--format", UnknownValue("format", text, {"md", "csv", "json"}));
}

}  // namespace

const CommandSpec& PowerCommandSpec() {
  static const CommandSpec spec{
      .name = "power",
      .usage = {"power R.json [--effect D] [--alpha A] [--power P] "
                "[--format md|csv|json]"},
      .summary =
          "start/goal pairs needed to detect each two planners' "
          "difference in success rate",
      .details =
          "n = ceil(((z(1-A/2) + z(P)) * s_d / D)^2), s_d the sd over "
          "pairs of the per-pair success-rate differences (paired "
          "normal approximation; K trials a pair); docs/power.md.",
      .options = {
          {.name = "effect",
           .value_name = "D",
           .default_text = "the observed difference",
           .help = "the success-rate difference to detect, in (0, 1]"},
          {.name = "alpha",
           .value_name = "A",
           .default_value = Fixed(PowerOptions{}.alpha, 2),
           .help = "two-sided significance level"},
          {.name = "power",
           .value_name = "P",
           .default_value = Fixed(PowerOptions{}.power, 2),
           .help = "the power wanted"},
          {.name = "format",
           .value_name = "md|csv|json",
           .default_value = "md",
           .help = "output format"},
      }};
  return spec;
}

int RunPowerCommand(const std::vector<std::string>& argv) {
  const CliArgs args(PowerCommandSpec(), argv);
  if (args.positional().size() != 1) {
    args.FailUsage();
  }
  const PowerOptions options = ParseOptions(args);
  const PowerFormat format = ParsePowerFormat(args);
  const std::string& file = args.positional()[0];
  const Report report = ReadReport(file);
  const std::vector<PowerRow> rows = PowerAnalysis(report, options);
  if (rows.empty()) {
    throw InputError(file, "episodes",
                     "no scenario with two planners: nothing to compare");
  }
  std::cout << FormatPower(rows, options, format);
  return 0;
}

}  // namespace povbench
