// The povbench command line (README.md, app/commands.h). Exit status: 0 done,
// 1 a gate failed, 2 bad input or usage (one line naming the file, the
// place and the problem), 3 an internal error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/input_error.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return povbench::RunCommand(args);
  } catch (const povbench::InputError& e) {
    std::cerr << "povbench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "povbench: internal error: " << e.what() << "\n";
    return 3;
  }
}
