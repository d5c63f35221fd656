#include "app/command_spec.h"

#include <algorithm>

namespace povbench {

namespace {

constexpr size_t kHelpColumn = 28;  // Where option meanings start.

}  // namespace

std::string Wrap(const std::string& text, size_t indent) {
  std::string out;
  size_t column = indent;
  bool line_empty = true;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find_first_of(" \n", start);
    if (end == std::string::npos) {
      end = text.size();
    }
    const std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) {
      continue;
    }
    if (!line_empty && column + 1 + word.size() > 79) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      line_empty = true;
    }
    if (!line_empty) {
      out += " ";
      ++column;
    }
    out += word;
    column += word.size();
    line_empty = false;
  }
  return out;
}

namespace {

// A paragraph of the details: indented ones (examples) stay as written.
std::string Paragraph(const std::string& text) {
  return text.rfind("  ", 0) == 0 ? text : Wrap(text, 0);
}

std::string OptionLine(const OptionSpec& o) {
  std::string left = "  --" + o.name;
  if (o.takes_value) {
    left += " " + (o.value_name.empty() ? std::string("VALUE") : o.value_name);
  }
  std::string help = o.help;
  const std::string& shown =
      o.default_text.empty() ? o.default_value : o.default_text;
  if (!shown.empty()) {
    help += (help.empty() ? "" : " ") + std::string("(default: ") + shown + ")";
  }
  if (o.repeatable) {
    help += " (repeatable)";
  }
  if (left.size() + 2 > kHelpColumn) {
    return left + "\n" + std::string(kHelpColumn, ' ') +
           Wrap(help, kHelpColumn) + "\n";
  }
  return left + std::string(kHelpColumn - left.size(), ' ') +
         Wrap(help, kHelpColumn) + "\n";
}

}  // namespace

std::string FormatCommandHelp(const CommandSpec& spec) {
  std::string out;
  for (size_t i = 0; i < spec.usage.size(); ++i) {
    out += (i == 0 ? "usage: " : "       ") + std::string("povbench ") +
           spec.usage[i] + "\n";
  }
  out += "\n" + Wrap(spec.summary, 0) + "\n";
  if (!spec.options.empty()) {
    out += "\noptions:\n";
    for (const OptionSpec& o : spec.options) {
      out += OptionLine(o);
    }
  }
  out += "  --help, -h                this help\n";
  if (!spec.details.empty()) {
    out += "\n";
    size_t start = 0;
    while (start <= spec.details.size()) {
      size_t end = spec.details.find("\n\n", start);
      if (end == std::string::npos) {
        end = spec.details.size();
      }
      out += Paragraph(spec.details.substr(start, end - start)) + "\n";
      if (end < spec.details.size()) {
        out += "\n";
      }
      start = end + 2;
    }
  }
  return out;
}

bool AsksForHelp(const std::vector<std::string>& argv) {
  return std::any_of(argv.begin(), argv.end(), [](const std::string& a) {
    return a == "--help" || a == "-h";
  });
}

}  // namespace povbench
