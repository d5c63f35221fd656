#pragma once

#include <string>
#include <string_view>

namespace povbench {

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF). Text from outside (a plugin's
// names and messages) must be, before it reaches JSON or a terminal.
bool IsValidUtf8(std::string_view text);

// `text` with every byte that is not part of well-formed UTF-8 replaced by
// U+FFFD, and control characters other than tab and newline by U+FFFD too:
// a message that can always be printed and written into a report.
std::string SanitizedUtf8(std::string_view text);

}  // namespace povbench
