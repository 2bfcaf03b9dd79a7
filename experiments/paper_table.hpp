// The paper's Table I (shared/reference/table1.csv): moving trusses, cost and queue per pair.
//   std::vector<std::string> tried;
//   std::optional<std::string> path = findPaperTable(tried);   // ../shared/reference/table1.csv
//   auto rows = readPaperTable(*path);                          // DataError when malformed
//   const PaperRow* r = findPaperRow(rows, "G1", "G2");
#pragma once

#include <optional>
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

// The first existing shared/reference/table1.csv seen from a checkout at run time: ../shared/...
// from the working directory, then beside each directory above the executable. Appends every
// path looked at to `tried`; nullopt when none exists.
std::optional<std::string> findPaperTable(std::vector<std::string>& tried);
// Throws MissingInputError when the file cannot be read, DataError when it is malformed.
std::vector<PaperRow> readPaperTable(const std::string& path);
const PaperRow* findPaperRow(const std::vector<PaperRow>& rows, const std::string& source, const std::string& target);

}  // namespace trussmorph::experiments
