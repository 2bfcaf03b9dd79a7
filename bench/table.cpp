#include "bench/table.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"

namespace trussmorph::bench {

namespace {

std::string full(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string shown(const Cell& cell) { return cell.value ? formatSpread(*cell.value, cell.precision) : cell.text; }

}  // namespace

Cell Cell::of(std::string text) { return Cell{std::move(text), std::nullopt, 0}; }
Cell Cell::integer(long long value) { return Cell{std::to_string(value), std::nullopt, 0}; }

Cell Cell::number(double value, int precision) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << value;
  return Cell{text.str(), std::nullopt, precision};
}

Cell Cell::spread(const Spread& value, int precision) { return Cell{"", value, precision}; }

Table::Table(std::string title, std::vector<std::string> columns) : title_(std::move(title)), columns_(std::move(columns)) {}

void Table::add(std::vector<Cell> row) {
  row.resize(columns_.size(), Cell::of(""));
  rows_.push_back(std::move(row));
}

void Table::note(std::string line) { notes_.push_back(std::move(line)); }

void Table::print(std::ostream& out) const {
  std::vector<std::size_t> width(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    width[c] = columns_[c].size();
    for (const auto& row : rows_) width[c] = std::max(width[c], shown(row[c]).size());
  }
  out << "\n== " << title_ << " ==\n";
  auto line = [&](auto cellText) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      out << (c == 0 ? std::left : std::right) << std::setw(static_cast<int>(width[c])) << cellText(c)
          << (c + 1 < columns_.size() ? "  " : "\n");
    }
  };
  line([&](std::size_t c) { return columns_[c]; });
  for (const auto& row : rows_) line([&](std::size_t c) { return shown(row[c]); });
  out << std::left;
  for (const std::string& n : notes_) out << "  " << n << "\n";
}

void Table::writeCsv(const std::string& path) const {
  std::vector<char> isSpread(columns_.size(), 0);
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < columns_.size(); ++c) isSpread[c] |= row[c].value.has_value();
  }
  std::ostringstream csv;
  auto put = [&](std::size_t c, const std::string& text) { csv << (c == 0 ? "" : ",") << text; };
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (!isSpread[c]) {
      put(c, core::csvField(columns_[c]));
      continue;
    }
    put(c, core::csvField(columns_[c] + "_median") + "," + core::csvField(columns_[c] + "_min") + "," + core::csvField(columns_[c] + "_max"));
  }
  csv << "\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const Cell& cell = row[c];
      if (!isSpread[c]) {
        put(c, core::csvField(cell.text));
      } else if (cell.value) {
        put(c, full(cell.value->median) + "," + full(cell.value->min) + "," + full(cell.value->max));
      } else {
        put(c, ",,");
      }
    }
    csv << "\n";
  }
  core::writeFileAtomically(path, csv.str());
}

}  // namespace trussmorph::bench
