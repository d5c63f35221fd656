#pragma once

#include <string>
#include <vector>

namespace povbench {

// Refuses, before any work, an output path (`--out`) that is a directory
// or names one of the command's inputs (which it would overwrite).
// Throws InputError naming the option and the problem.
void CheckOutputPath(const std::string& out,
                     const std::vector<std::string>& inputs);

}  // namespace povbench
