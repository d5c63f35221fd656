#include "common/input_error.h"

#include <utility>

namespace povbench {
namespace {

// The longest part of the line shown: a value quoted from a huge input (a
// million-element array) is cut in the middle, not printed whole.
constexpr size_t kMaxPartChars = 400;

std::string Bounded(const std::string& text) {
  if (text.size() <= kMaxPartChars) {
    return text;
  }
  const size_t keep = kMaxPartChars / 2;
  return text.substr(0, keep) + " [... " +
         std::to_string(text.size() - 2 * keep) + " characters ...] " +
         text.substr(text.size() - keep);
}

std::string Compose(const std::string& file, const std::string& place,
                    const std::string& problem) {
  std::string line = file.empty() ? std::string("<input>") : Bounded(file);
  if (!place.empty()) {
    line += ": " + Bounded(place);
  }
  // One line: a newline in a quoted value would split it.
  std::string text = line + ": " + Bounded(problem);
  for (char& c : text) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  return text;
}

}  // namespace

InputError::InputError(std::string file, std::string place, std::string problem)
    : std::runtime_error(Compose(file, place, problem)),
      file_(std::move(file)),
      place_(std::move(place)),
      problem_(std::move(problem)) {}

}  // namespace povbench
