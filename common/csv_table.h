// A CSV file with a header row, as text cells: what the report and other
// readers of the toolkit's own CSV outputs (metrics.csv, eval.csv, ...)
// need. Rows shorter than the header (a resumed run's older sessions wrote
// fewer columns) are padded with empty cells instead of being dropped.
#ifndef T2M_COMMON_CSV_TABLE_H_
#define T2M_COMMON_CSV_TABLE_H_

#include <string>
#include <vector>

namespace t2m::common {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each header.size() cells

  // Index of `name` in the header, -1 if absent.
  int Column(const std::string& name) const;
  // The column as numbers; empty or non-numeric cells are NaN.
  std::vector<double> Numbers(int column) const;
};

// No quoting: the toolkit's CSVs have none. Throws std::invalid_argument
// naming the file and line for an empty file or a row longer than the
// header.
CsvTable ParseCsv(const std::string& text, const std::string& name);
CsvTable ReadCsvFile(const std::string& path, const std::string& what);

}  // namespace t2m::common

#endif  // T2M_COMMON_CSV_TABLE_H_
