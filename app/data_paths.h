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

// A file the user names (a suite or scenario to run): itself when it
// exists or is absolute; a relative path that is not in the current
// directory is looked for as one of povbench's own files (the same places
// as DefaultDataPath), so `povbench run scenarios/env1.json` works from any
// directory. Throws InputError naming every place looked at.
std::string InputPath(const std::string& given);

}  // namespace povbench
