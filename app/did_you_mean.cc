#include "app/did_you_mean.h"

#include <algorithm>
#include <cctype>

namespace povbench {

namespace {

char Lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// Damerau-Levenshtein distance (optimal string alignment), case ignored.
size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1,
                                     std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) {
    d[i][0] = i;
  }
  for (size_t j = 0; j <= b.size(); ++j) {
    d[0][j] = j;
  }
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = Lower(a[i - 1]) == Lower(b[j - 1]) ? 0 : 1;
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && Lower(a[i - 1]) == Lower(b[j - 2]) &&
          Lower(a[i - 2]) == Lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The only known name that `given` begins, if exactly one does.
std::optional<std::string> OnlyPrefixOf(std::string_view given,
                                        const std::vector<std::string>& known) {
  std::optional<std::string> found;
  for (const std::string& name : known) {
    if (name.size() > given.size() && name.rfind(given, 0) == 0) {
      if (found) {
        return std::nullopt;
      }
      found = name;
    }
  }
  return found;
}

}  // namespace

std::optional<std::string> NearestName(std::string_view given,
                                       const std::vector<std::string>& known) {
  if (given.empty() ||
      std::find(known.begin(), known.end(), given) != known.end()) {
    return std::nullopt;  // Nothing to correct.
  }
  std::optional<std::string> best;
  size_t best_distance = 0;
  bool tie = false;
  for (const std::string& name : known) {
    const size_t distance = EditDistance(given, name);
    if (distance > std::max<size_t>(1, name.size() / 3)) {
      continue;
    }
    if (!best || distance < best_distance) {
      best = name;
      best_distance = distance;
      tie = false;
    } else if (distance == best_distance && name != *best) {
      tie = true;
    }
  }
  if (best && !tie) {
    return best;
  }
  return best ? std::nullopt : OnlyPrefixOf(given, known);
}

std::string DidYouMean(std::string_view given,
                       const std::vector<std::string>& known) {
  const std::optional<std::string> name = NearestName(given, known);
  return name ? "; did you mean \"" + *name + "\"?" : "";
}

std::string UnknownValue(std::string_view kind, std::string_view given,
                         const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) {
    list += (list.empty() ? "" : ", ") + k;
  }
  return "unknown " + std::string(kind) + " \"" + std::string(given) + "\"" +
         DidYouMean(given, known) + " (known: " + list + ")";
}

}  // namespace povbench
