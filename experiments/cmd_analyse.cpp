#include <charconv>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/parse_integer.hpp"
#include "experiments/commands.hpp"
#include "experiments/mechanics_options.hpp"
#include "mechanics/analysis.hpp"
#include "planning/structural_members.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

namespace {

const std::string kAnalyseSynopsis =
    "analyse STRUCTURE [--model frame|pin] [--mechanics FILE] [--set KEY=VALUE]... [--load X,Y,Z:FX,FY,FZ]... "
    "[--forces forces.csv] [--json] [--print-mechanics]";

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1) {
    out.push_back(text.substr(start, comma - start));
  }
  out.push_back(text.substr(start));
  return out;
}

// "X,Y,Z:FX,FY,FZ": a lattice node and a force in newtons.
mechanics::PointForce parseLoad(const std::string& item) {
  const std::string where = "--load '" + item.substr(0, 60) + "'";
  const auto colon = item.find(':');
  if (colon == std::string::npos) throw UsageError(where + ": expected X,Y,Z:FX,FY,FZ");
  const auto node = splitCommas(item.substr(0, colon));
  const auto force = splitCommas(item.substr(colon + 1));
  if (node.size() != 3 || force.size() != 3) throw UsageError(where + ": expected X,Y,Z:FX,FY,FZ");
  mechanics::PointForce out;
  out.at = {core::parseInteger<int>(node[0], where), core::parseInteger<int>(node[1], where), core::parseInteger<int>(node[2], where)};
  for (int i = 0; i < 3; ++i) {
    const std::string& text = force[static_cast<std::size_t>(i)];
    double value = 0;
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || stop != text.data() + text.size() || !std::isfinite(value)) {
      throw UsageError(where + ": '" + text.substr(0, 20) + "' is not a force in newtons");
    }
    out.newtons(i) = value;
  }
  return out;
}

nlohmann::json vectorJson(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json nodeJson(const mechanics::Point& p) { return nlohmann::json::array({p.x, p.y, p.z}); }

std::string nodeText(const mechanics::Point& p) { return planning::toString(planning::toNode(p)); }

std::string forcesCsv(const planning::Structure& s, const mechanics::Analysis& a, const mechanics::MechanicsParams& p) {
  std::string out = "ax,ay,az,bx,by,bz,type,length_m,axial_N,moment_Nm,utilisation\n";
  for (std::size_t i = 0; i < s.bars.size(); ++i) {
    const planning::Bar& b = s.bars[i];
    const auto type = planning::typeOf(b);
    out += core::csvRecord({std::to_string(b.a.x), std::to_string(b.a.y), std::to_string(b.a.z), std::to_string(b.b.x),
                      std::to_string(b.b.y), std::to_string(b.b.z), std::string(planning::toString(type)),
                      core::csvDouble(p.barLengthM(static_cast<int>(type))), core::csvDouble(a.members[i].axialN),
                      core::csvDouble(a.members[i].momentNm), core::csvDouble(a.members[i].utilisation)});
  }
  return out;
}

}  // namespace

int runAnalyseCommand(const Args& args, std::ostream& out) {
  po::options_description options("analyse options");
  options.add_options()("structure", po::value<std::string>(), ("the structure (positional): " + planning::structureRefGrammar()).c_str())(
      "load", po::value<std::vector<std::string>>(), "a point force X,Y,Z:FX,FY,FZ in newtons at a node (repeatable)")(
      "forces", po::value<std::string>(), "write per-bar forces CSV here")(
      "json", "print the result as one JSON object");
  addMechanicsOptions(options);
  po::positional_options_description positional;
  positional.add("structure", 1);
  const auto vm = parseCommandLine(args, options, positional, kAnalyseSynopsis, out);
  if (!vm) return 0;
  const mechanics::MechanicsChoice choice = mechanicsFrom(*vm);
  if (vm->count("print-mechanics")) {
    out << mechanics::mechanicsToIni(choice.params);
    return 0;
  }
  const planning::Structure structure = structureArg(requiredArg(*vm, "structure", kAnalyseSynopsis), "structure");
  mechanics::LoadCase loads;
  if (vm->count("load")) {
    for (const std::string& item : (*vm)["load"].as<std::vector<std::string>>()) loads.forces.push_back(parseLoad(item));
  }
  const auto members = planning::toMembers(structure.bars);
  const mechanics::Analysis a = mechanics::analyse(members, loads, choice.params, choice.model);
  if (vm->count("forces")) {
    if (a.mechanism) throw DataError(structure.name + ": a mechanism has no member forces (--forces not written)");
    core::writeFileAtomically((*vm)["forces"].as<std::string>(), forcesCsv(structure, a, choice.params));
  }
  if (vm->count("json")) {
    nlohmann::json doc;
    doc["structure"] = structure.name;
    doc["model"] = std::string(mechanics::toString(choice.model));
    doc["bars"] = structure.bars.size();
    doc["mechanism"] = a.mechanism;
    doc["mode_nodes"] = nlohmann::json::array();
    for (const auto& p : a.modeNodes) doc["mode_nodes"].push_back(nodeJson(p));
    doc["max_utilisation"] = a.mechanism ? nlohmann::json() : nlohmann::json(a.maxUtilisation);
    doc["worst_bar"] = nlohmann::json();
    if (!a.mechanism && a.worstMember) {
      doc["worst_bar"] = planning::toString(structure.bars[*a.worstMember]);
    }
    doc["max_deflection_m"] = a.mechanism ? nlohmann::json() : nlohmann::json(a.maxDeflectionM);
    doc["total_load_N"] = vectorJson(a.totalLoadN);
    doc["reaction_N"] = a.mechanism ? nlohmann::json() : vectorJson(a.reactionN);
    doc["residual"] = a.residual;
    out << doc.dump() << "\n";
  } else {
    out << "structure   " << structure.name << " (" << structure.bars.size() << " bars, " << a.nodes.size()
        << " nodes), model " << mechanics::toString(choice.model) << "\n";
    out << "load        " << -a.totalLoadN.z() << " N down (resultant " << a.totalLoadN.x() << ", "
        << a.totalLoadN.y() << ", " << a.totalLoadN.z() << " N)\n";
    if (a.mechanism) {
      out << "mechanism   yes: a zero-energy mode moves";
      for (const auto& p : a.modeNodes) out << " " << nodeText(p);
      out << "\n";
    } else {
      out << "mechanism   no\n";
      out << "reaction    " << a.reactionN.x() << ", " << a.reactionN.y() << ", " << a.reactionN.z() << " N\n";
      out << "utilisation " << a.maxUtilisation << " (max), bar "
          << (a.worstMember ? planning::toString(structure.bars[*a.worstMember]) : "-") << "\n";
      out << "deflection  " << a.maxDeflectionM << " m (max), at "
          << (a.maxDeflectionNode ? nodeText(*a.maxDeflectionNode) : "-") << "\n";
      out << "residual    " << a.residual << " (|K u - f| / |f|)\n";
    }
  }
  if (a.mechanism) {
    std::cerr << "trussmorph analyse: " << structure.name << ": mechanism (singular stiffness)\n";
    return 1;
  }
  return 0;
}

}  // namespace trussmorph::experiments
