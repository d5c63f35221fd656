#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace povbench {

// The known name a mistyped `given` most likely meant: the nearest by edit
// distance (insertions, deletions, substitutions and swaps of neighbours,
// case ignored) when it is within a third of the name's length (at least
// one edit), or the only known name that starts with `given`; nullopt when
// `given` is itself known, none is that close or two are equally close.
std::optional<std::string> NearestName(std::string_view given,
                                       const std::vector<std::string>& known);

// "; did you mean \"x\"?" for the nearest name, or "".
std::string DidYouMean(std::string_view given,
                       const std::vector<std::string>& known);

// "unknown KIND \"given\"; did you mean \"x\"? (known: a, b, c)": the
// problem of an option value that is none of `known`.
std::string UnknownValue(std::string_view kind, std::string_view given,
                         const std::vector<std::string>& known);

}  // namespace povbench
