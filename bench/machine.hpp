// Where the numbers come from: CPU, cores, load, compiler, build type and source version.
//   Machine m = describeMachine();
//   printMachine(m, std::cout);   // one "key: value" line each
#pragma once

#include <ostream>
#include <string>

namespace trussmorph::bench {

struct Machine {
  std::string cpu;        // "model name" from /proc/cpuinfo
  unsigned cores = 0;     // online logical CPUs
  std::string load;       // /proc/loadavg's 1, 5 and 15 minute averages at the start
  std::string compiler;   // "g++ " __VERSION__
  std::string buildType;  // CMAKE_BUILD_TYPE of this build
  std::string source;     // git describe when the build was configured
};

Machine describeMachine();
void printMachine(const Machine& machine, std::ostream& out);

}  // namespace trussmorph::bench
