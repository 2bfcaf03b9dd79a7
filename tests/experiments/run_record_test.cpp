#include <catch2/catch.hpp>

#include <optional>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "experiments/sweep/journal.hpp"
#include "experiments/sweep/run_record.hpp"
#include "sweep_test_support.hpp"

using namespace trussmorph::testing;
using trussmorph::experiments::readRunRecords;
using trussmorph::experiments::RunColumn;
using trussmorph::experiments::runColumns;
using trussmorph::experiments::RunRecord;
using trussmorph::experiments::RunStatus;

namespace {

const std::string kColumnsDoc = std::string(TRUSSMORPH_TEST_DATA) + "/../../docs/csv-columns.md";

// One row "| `name` | unit | ... |" of the table: its name and unit, "–" read as no unit.
// (Parsed by hand: GCC 12 warns inside <regex> under the sanitizer build.)
std::optional<std::pair<std::string, std::string>> columnRow(const std::string& line) {
  const std::string open = "| `";
  if (line.rfind(open, 0) != 0 || line.back() != '|') return std::nullopt;
  const std::size_t nameEnd = line.find('`', open.size());
  if (nameEnd == std::string::npos || line.compare(nameEnd, 4, "` | ") != 0) return std::nullopt;
  const std::size_t unitBegin = nameEnd + 4;
  const std::size_t unitEnd = line.find('|', unitBegin);
  if (unitEnd == std::string::npos || unitEnd == line.size() - 1) return std::nullopt;
  std::string unit = line.substr(unitBegin, unitEnd - unitBegin);
  unit.erase(unit.find_last_not_of(' ') + 1);
  return std::pair{line.substr(open.size(), nameEnd - open.size()), unit == "–" ? "" : unit};
}

// The (name, unit) pairs of the table under "## Columns".
std::vector<std::pair<std::string, std::string>> documentedColumns() {
  std::istringstream doc(readWholeFile(kColumnsDoc));
  std::vector<std::pair<std::string, std::string>> columns;
  bool inSection = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Columns";
    if (!inSection || line.empty()) continue;
    if (auto row = columnRow(line)) columns.push_back(*row);
  }
  return columns;
}

// A sweep with ok, livelock and input_error runs: every kind of empty field appears.
std::string mixedSweep(const ScratchDir& dir) {
  const CliRun sweep = runTrussmorph({"sweep", "--pair", "G1->G2", "--pair", "G2->no-such-file.json", "--robots", "1,2",
                                      "--policies", "sequential,window", "--max-events", "400", "-o",
                                      dir.file("runs.csv"), "-q"});
  INFO(sweep.err);
  REQUIRE(sweep.status == 0);
  return readWholeFile(dir.file("runs.csv"));
}

}  // namespace

TEST_CASE("docs/csv-columns.md lists every runs.csv column with its unit, in file order") {
  std::vector<std::pair<std::string, std::string>> table;
  for (const RunColumn& c : runColumns()) table.emplace_back(c.name, c.unit);
  const auto documented = documentedColumns();
  REQUIRE(documented.size() > 40);
  CHECK(documented == table);
}

TEST_CASE("the runs.csv header is the column table's names and a typo'd column name does not exist") {
  const CsvRecord& header = trussmorph::experiments::runHeader();
  REQUIRE(header.size() == runColumns().size());
  for (std::size_t i = 0; i < header.size(); ++i) CHECK(header[i] == runColumns()[i].name);
  CHECK(trussmorph::experiments::isWallTimeColumn("plan_wall_s"));
  CHECK(trussmorph::experiments::isWallTimeColumn("sim_wall_s"));
  CHECK_FALSE(trussmorph::experiments::isWallTimeColumn("makespan_s"));
  CHECK_FALSE(trussmorph::experiments::isWallTimeColumn("plan_wal_s"));
}

TEST_CASE("a runs.csv read back as typed records gives the statuses and empty fields it holds and writes the same bytes") {
  ScratchDir dir;
  const std::string text = mixedSweep(dir);
  const auto rows = readRunRecords(text, "runs.csv", false);
  REQUIRE(rows.size() == 8);
  const std::vector<CsvRecord> csv = csvRows(dir.file("runs.csv"));
  std::multiset<std::string> statuses;
  for (const auto& [id, r] : rows) {
    INFO("run " << id);
    CHECK(r.runId == id);
    CHECK(r.pair == columnValues(csv, "pair").at(id));
    statuses.insert(std::string(toString(r.status)));
    if (r.status == RunStatus::ok) {
      CHECK(r.makespanS.has_value());
      CHECK(r.costHops.has_value());
    } else {
      CHECK_FALSE(r.makespanS.has_value());
      CHECK(!r.reason.empty());
    }
    if (r.status == RunStatus::input_error) {
      CHECK_FALSE(r.planMoves.has_value());
      CHECK_FALSE(r.actionCount[0].has_value());
      CHECK(r.targetName.empty());
    }
  }
  CHECK(statuses.count("input_error") == 4);
  CHECK(statuses.count("input_error") + statuses.count("ok") + statuses.count("livelock") == 8);
  CHECK(trussmorph::experiments::runsCsvText(rows) == text);
}

TEST_CASE("a runs.csv field that does not read as its column's type is refused naming the record and the column") {
  ScratchDir dir;
  const std::string text = mixedSweep(dir);
  std::vector<CsvRecord> records = csvRows(dir.file("runs.csv"));
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(records.front().begin(), records.front().end(), name) - records.front().begin());
  };
  const auto rewritten = [&](const std::string& name, const std::string& value) {
    std::vector<CsvRecord> changed = records;
    changed.at(2).at(column(name)) = value;
    std::string out;
    for (const CsvRecord& r : changed) out += trussmorph::core::csvRecord(r);
    return out;
  };
  CHECK_THROWS_WITH(readRunRecords(rewritten("makespan_s", "fast"), "p.csv", false),
                    Catch::Contains("p.csv: record 3: makespan_s") && Catch::Contains("'fast'"));
  CHECK_THROWS_WITH(readRunRecords(rewritten("robots", "-x"), "p.csv", false), Catch::Contains("record 3: robots"));
  CHECK_THROWS_WITH(readRunRecords(rewritten("status", "fine"), "p.csv", false),
                    Catch::Contains("record 3: status: unknown status 'fine'"));
  CHECK_THROWS_WITH(readRunRecords(rewritten("wait_s", "inf"), "p.csv", false), Catch::Contains("record 3: wait_s"));
  CHECK_THROWS_AS(readRunRecords(rewritten("run_id", "0"), "p.csv", false), trussmorph::DataError);  // twice
  CHECK(readRunRecords(rewritten("reason", "any text, \"quoted\""), "p.csv", false).at(1).reason == "any text, \"quoted\"");
}
