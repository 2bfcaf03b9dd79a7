#include "experiments/cli.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <exception>
#include <string_view>

#include <boost/program_options/errors.hpp>

#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "core/version.hpp"

namespace trussmorph::experiments {

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(const Args&, std::ostream&);
};

constexpr std::array kCommands{
    Command{"plan", "plan the reconfiguration of SOURCE into TARGET, write the plan file", runPlanCommand},
    Command{"check", "replay a plan file and report the first violated invariant", runCheckCommand},
    Command{"analyse", "structural analysis of a structure: forces, utilisation, deflection, mechanisms", runAnalyseCommand},
    Command{"generate", "write a generated structure file (box, tower, random polycube)", runGenerateCommand},
    Command{"simulate", "simulate K hinge robots executing a plan; makespan, counts, trace", runSimulateCommand},
    Command{"check-trace", "replay a simulation trace against its plan, report the first broken rule", runCheckTraceCommand},
    Command{"view", "write a self-contained 3D replay page (HTML) of a plan or a simulation trace", runViewCommand},
    Command{"sweep", "run a grid of plan + simulate runs into a tidy runs.csv (resumable, sharded)", runSweepCommand},
    Command{"merge", "combine the part files of a sharded sweep into one runs.csv", runMergeCommand},
    Command{"demo", "the README main job: the default sweep, Table I beside the paper, makespan by robots", runDemoCommand},
};

void printUsage(std::ostream& out) {
  out << "usage: trussmorph COMMAND [OPTIONS]   (trussmorph COMMAND --help for its options)\n\ncommands:\n";
  for (const Command& c : kCommands) {
    out << "  " << c.name << std::string(12 - c.name.size(), ' ') << c.summary << "\n";
  }
}

// Flushes `out` and turns a failed write (a full disk, a closed pipe) into status 73, so no
// output is lost silently.
int flushed(int status, std::ostream& out, std::ostream& err, const std::string& prefix) {
  errno = 0;
  out.flush();
  if (out) return status;
  err << prefix << ": cannot write standard output" << (errno != 0 ? std::string(": ") + std::strerror(errno) : "") << "\n";
  return 73;
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    printUsage(err);
    return 64;
  }
  const std::string& name = args.front();
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(out);
    return flushed(0, out, err, "trussmorph");
  }
  if (name == "--version") {
    out << "trussmorph " << core::versionString() << "\n";
    return flushed(0, out, err, "trussmorph");
  }
  for (const Command& c : kCommands) {
    if (c.name != name) continue;
    const Args rest(args.begin() + 1, args.end());
    try {
      return flushed(c.run(rest, out), out, err, "trussmorph " + name);
    } catch (const Error& e) {
      err << "trussmorph " << name << ": " << e.what() << "\n";
      return e.exitCode();
    } catch (const boost::program_options::error& e) {
      err << "trussmorph " << name << ": " << e.what() << " (see trussmorph " << name << " --help)\n";
      return 64;
    } catch (const std::exception& e) {
      err << "trussmorph " << name << ": internal error: " << e.what() << "\n";
      return 70;
    }
  }
  err << "trussmorph: unknown command '" << name << "'\n";
  printUsage(err);
  return 64;
}

}  // namespace trussmorph::experiments
