// A result table: printed aligned on stdout, written as CSV (a spread cell becomes three columns).
//   Table t("engine", {"pending", "events/s"});
//   t.add({Cell::integer(1000), Cell::spread(rates, 0)});  t.print(std::cout);  t.writeCsv("engine.csv");
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench/spread.hpp"

namespace trussmorph::bench {

struct Cell {
  std::string text;             // what both outputs show; empty with a spread
  std::optional<Spread> value;  // "median [min, max]" on stdout; _median, _min, _max in the CSV
  int precision = 0;

  static Cell of(std::string text);
  static Cell integer(long long value);
  static Cell number(double value, int precision);
  static Cell spread(const Spread& value, int precision);
};

class Table {
 public:
  Table(std::string title, std::vector<std::string> columns);

  // A row has one cell per column; a column is a spread column when its first row's cell is one.
  void add(std::vector<Cell> row);
  // A line printed under the table (skips, limits, failures); not in the CSV.
  void note(std::string line);

  void print(std::ostream& out) const;
  // Spreads are written with 9 significant digits; throws OutputError when the file cannot be written.
  void writeCsv(const std::string& path) const;

 private:
  std::string title_;
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
  std::vector<std::string> notes_;
};

}  // namespace trussmorph::bench
