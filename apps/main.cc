// graspsynth: the command-line entry point.
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return graspsynth::cli::Main(args, std::cout, std::cerr);
}
