#include "experiments/paper_table.hpp"

#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace trussmorph::experiments {

std::string defaultPaperTablePath() { return std::string(TRUSSMORPH_SOURCE_DIR) + "/../shared/reference/table1.csv"; }

std::vector<PaperRow> readPaperTable(const std::string& path) {
  std::vector<PaperRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  if (line.rfind("source,target,moving_trusses,cost_steps,total_queue", 0) != 0) {
    throw DataError(path + ": line 1: unexpected header '" + line + "'");
  }
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::stringstream fields(line);
    PaperRow row;
    std::string moving, cost, queue;
    std::getline(fields, row.source, ',');
    std::getline(fields, row.target, ',');
    std::getline(fields, moving, ',');
    std::getline(fields, cost, ',');
    std::getline(fields, queue, ',');
    try {
      row.moving = std::stol(moving);
      row.cost = std::stol(cost);
      row.queue = std::stol(queue);
    } catch (const std::exception&) {
      throw DataError(path + ": line " + std::to_string(number) + ": expected 5 fields with 3 integers, got '" + line + "'");
    }
    rows.push_back(row);
  }
  return rows;
}

const PaperRow* findPaperRow(const std::vector<PaperRow>& rows, const std::string& source, const std::string& target) {
  for (const PaperRow& r : rows) {
    if (r.source == source && r.target == target) return &r;
  }
  return nullptr;
}

}  // namespace trussmorph::experiments
