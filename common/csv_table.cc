#include "common/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/input_file.h"

namespace t2m::common {
namespace {

std::vector<std::string> SplitRow(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::Numbers(int column) const {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) {
    const std::string& cell = row[column];
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    values.push_back(cell.empty() || *end != '\0'
                         ? std::numeric_limits<double>::quiet_NaN()
                         : v);
  }
  return values;
}

CsvTable ParseCsv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  CsvTable table;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitRow(line);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() > table.header.size())
      throw std::invalid_argument(
          "'" + name + "' line " + std::to_string(number) + ": " +
          std::to_string(cells.size()) + " cells, the header has " +
          std::to_string(table.header.size()));
    cells.resize(table.header.size());
    table.rows.push_back(std::move(cells));
  }
  if (table.header.empty())
    throw std::invalid_argument("'" + name + "' is empty (no CSV header)");
  return table;
}

CsvTable ReadCsvFile(const std::string& path, const std::string& what) {
  return ParseCsv(ReadInputFile(path, what), path);
}

}  // namespace t2m::common
