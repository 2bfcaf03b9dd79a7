// The paper's Table I (shared/reference/table1.csv): moving trusses, cost and queue per pair.
//   auto rows = readPaperTable(defaultPaperTablePath());   // empty when the file is absent
//   const PaperRow* r = findPaperRow(rows, "G1", "G2");
#pragma once

#include <string>
#include <vector>

namespace trussmorph::experiments {

struct PaperRow {
  std::string source;
  std::string target;
  long moving = 0;
  long cost = 0;
  long queue = 0;
};

// The path next to the source tree: ../shared/reference/table1.csv.
std::string defaultPaperTablePath();
// Empty when the file does not exist; DataError when it exists but is malformed.
std::vector<PaperRow> readPaperTable(const std::string& path);
const PaperRow* findPaperRow(const std::vector<PaperRow>& rows, const std::string& source, const std::string& target);

}  // namespace trussmorph::experiments
