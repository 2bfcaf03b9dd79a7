#include <iostream>
#include <string>
#include <vector>

#include "experiments/cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return trussmorph::experiments::runCli(args, std::cout, std::cerr);
}
