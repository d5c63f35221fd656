#pragma once

#include <string>

namespace povbench {

// The path of one of povbench's own files (`relative` to a checkout's root,
// e.g. "scenarios/suites/paper.json"), so that commands work from any
// directory: the current directory when it holds the file (a checkout's
// root), else beside the binary: its checkout (BIN/../ for build/povbench)
// or its installation (BIN/../share/povbench/). Throws InputError naming
// every place looked at when none holds it.
std::string DefaultDataPath(const std::string& relative);

}  // namespace povbench
