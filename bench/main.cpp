// trussmorph-bench: planner, engine, simulator and sweep benchmarks (docs/performance.md).
//   trussmorph-bench --quick --out build/release/bench-quick    // a few seconds, as CI runs it
//   trussmorph-bench --out bench-full --parts planner,engine    // the full sizes of two parts
#include <algorithm>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench/child.hpp"
#include "bench/engine_bench.hpp"
#include "bench/machine.hpp"
#include "bench/mechanics_bench.hpp"
#include "bench/order_bench.hpp"
#include "bench/order_speed_bench.hpp"
#include "bench/planner_bench.hpp"
#include "bench/scaling_bench.hpp"
#include "bench/simulator_bench.hpp"
#include "bench/sweep_bench.hpp"
#include "core/errors.hpp"

namespace {

using trussmorph::UsageError;
using namespace trussmorph::bench;

constexpr const char* kUsage =
    "usage: trussmorph-bench [--quick] [--out DIR] [--parts planner,engine,simulator,scaling,sweep,mechanics,orders,order-speed] "
    "[--repetitions N] [--trussmorph PATH]\n";

const std::vector<std::pair<std::string, std::function<PartResult(const BenchConfig&)>>> kParts = {
    {"planner", benchPlanner}, {"engine", benchEngine}, {"simulator", benchSimulator}, {"scaling", benchScaling},
    {"sweep", benchSweep}, {"mechanics", benchMechanics}, {"orders", benchOrders}, {"order-speed", benchOrderSpeed}};

struct Options {
  BenchConfig config;
  std::vector<std::string> parts;
};

std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1) {
    items.push_back(text.substr(start, comma - start));
  }
  items.push_back(text.substr(start));
  return items;
}

Options parse(int argc, char** argv) {
  Options o;
  o.config.outDir = "bench-out";
  o.config.trussmorph = TRUSSMORPH_CLI_PATH;
  for (const auto& part : kParts) o.parts.push_back(part.first);
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(flag + " needs a value\n" + kUsage);
      return argv[++i];
    };
    if (flag == "--quick") {
      o.config.quick = true;
    } else if (flag == "--out") {
      o.config.outDir = value();
    } else if (flag == "--trussmorph") {
      o.config.trussmorph = value();
    } else if (flag == "--repetitions") {
      const std::string n = value();
      if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) < 1) {
        throw UsageError("--repetitions: expected a positive integer, got '" + n + "'");
      }
      o.config.repetitions = std::stoi(n);
    } else if (flag == "--parts") {
      o.parts = commaList(value());
      for (const std::string& p : o.parts) {
        if (std::none_of(kParts.begin(), kParts.end(), [&](const auto& k) { return k.first == p; })) {
          throw UsageError("--parts: unknown part '" + p + "'\n" + kUsage);
        }
      }
    } else if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else {
      throw UsageError("unknown argument '" + flag + "'\n" + kUsage);
    }
  }
  if (o.config.quick) o.config.repetitions = std::min(o.config.repetitions, 3);
  return o;
}

int run(const Options& o) {
  std::filesystem::create_directories(o.config.outDir);
  const Machine machine = describeMachine();
  std::cout << "trussmorph-bench" << (o.config.quick ? " --quick" : "") << ", " << o.config.repetitions
            << " repetitions per figure at most (median [min, max])\n";
  printMachine(machine, std::cout);
  std::cout << "memory:     each case runs in a forked child; peak RSS = its ru_maxrss (a no-op child: "
            << baselineRssKiB() / 1024.0 << " MiB)\n";
  Table about("machine", {"key", "value"});
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"cpu", machine.cpu}, {"cores", std::to_string(machine.cores)}, {"load", machine.load},
           {"compiler", machine.compiler}, {"build_type", machine.buildType}, {"source", machine.source},
           {"quick", o.config.quick ? "1" : "0"}}) {
    about.add({Cell::of(key), Cell::of(value)});
  }
  about.writeCsv(o.config.outDir + "/machine.csv");
  std::vector<std::string> failures;
  for (const auto& [name, bench] : kParts) {
    if (std::find(o.parts.begin(), o.parts.end(), name) == o.parts.end()) continue;
    PartResult r = bench(o.config);
    r.table.print(std::cout);
    r.table.writeCsv(o.config.outDir + "/" + name + ".csv");
    failures.insert(failures.end(), r.failures.begin(), r.failures.end());
  }
  std::cout << "\nCSV files in " << o.config.outDir << "\n";
  if (failures.empty()) return 0;
  std::cerr << "\n!!!!!!!! BENCH FAILED: " << failures.size() << " inconsistent result(s) !!!!!!!!\n";
  for (const std::string& f : failures) std::cerr << "!!! " << f << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const trussmorph::Error& e) {
    std::cerr << "trussmorph-bench: " << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "trussmorph-bench: internal error: " << e.what() << "\n";
    return 70;
  }
}
