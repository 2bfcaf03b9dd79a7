#include "bench/machine.hpp"

#include <fstream>
#include <sstream>
#include <thread>

#include "git_describe.hpp"  // generated at build time (cmake/GitDescribe.cmake)

namespace trussmorph::bench {

namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  return "unknown";
}

std::string loadAverages() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

}  // namespace

Machine describeMachine() {
#if defined(__clang__)
  const std::string compiler = "clang " __VERSION__;
#else
  const std::string compiler = "g++ " __VERSION__;
#endif
  return Machine{cpuModel(), std::thread::hardware_concurrency(), loadAverages(), compiler, TRUSSMORPH_BUILD_TYPE,
                 TRUSSMORPH_GIT_DESCRIBE};
}

void printMachine(const Machine& machine, std::ostream& out) {
  out << "machine:    " << machine.cpu << ", " << machine.cores << " logical cores\n"
      << "load:       " << machine.load << " (1, 5, 15 min averages at start)\n"
      << "compiler:   " << machine.compiler << "\n"
      << "build type: " << machine.buildType << "\n"
      << "source:     " << machine.source << "\n";
}

}  // namespace trussmorph::bench
