#include "sim/eval/paper_results.h"
#include "common/input_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace t2m::sim {
namespace {

double ParseValue(const std::string& cell, const std::string& where) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != cell.size() || !std::isfinite(v) || v < 0)
    throw std::invalid_argument(where + ": '" + cell +
                                "' is not a non-negative number");
  return v;
}

// "a / b / c / avg", three significant digits each; avg < 0: the mean.
std::string Cells(const std::vector<double>& values, double avg) {
  std::string out;
  double sum = 0;
  char buffer[32];
  for (double v : values) {
    std::snprintf(buffer, sizeof(buffer), "%.3g", v);
    out += std::string(buffer) + " / ";
    sum += v;
  }
  std::snprintf(buffer, sizeof(buffer), "%.3g",
                avg >= 0 ? avg : sum / values.size());
  return out + buffer;
}

}  // namespace

std::vector<PaperResult> ParsePaperResults(const std::string& text,
                                           const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "method,shape,rs,rt,sr")
    throw std::invalid_argument(
        source + ": expected the header 'method,shape,rs,rt,sr'");
  std::vector<PaperResult> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = source + " line " + std::to_string(number);
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() != 5)
      throw std::invalid_argument(where + ": expected 5 columns, got " +
                                  std::to_string(cells.size()));
    out.push_back({cells[0], cells[1], ParseValue(cells[2], where),
                   ParseValue(cells[3], where), ParseValue(cells[4], where)});
  }
  if (out.empty()) throw std::invalid_argument(source + ": no results");
  return out;
}

std::vector<PaperResult> ReadPaperResults(const std::string& path) {
  return ParsePaperResults(common::ReadInputFile(path, "paper results"), path);
}

std::string FormatPaperResults(const std::vector<PaperResult>& results) {
  std::vector<std::string> order;  // methods in file order
  std::map<std::string, std::vector<const PaperResult*>> rows;
  for (const PaperResult& r : results) {
    if (rows[r.method].empty()) order.push_back(r.method);
    rows[r.method].push_back(&r);
  }
  std::string out =
      "| method (paper, IsaacGym, trained per shape) | RS cyl / sq / hex / "
      "avg | RT [s/rev] cyl / sq / hex / avg | SR cyl / sq / hex / avg |\n"
      "|---|---|---|---|\n";
  for (const std::string& method : order) {
    std::vector<double> rs, rt, sr;
    PaperResult avg{method, "avg", -1, -1, -1};
    // The paper's own three shapes, in its column order.
    for (const std::string shape : {"cylinder", "square", "hexagon"})
      for (const PaperResult* r : rows[method])
        if (r->shape == shape) {
          rs.push_back(r->rs);
          rt.push_back(r->rt);
          sr.push_back(r->sr);
        }
    for (const PaperResult* r : rows[method])
      if (r->shape == "avg") avg = *r;
    out += "| " + method + " | " + Cells(rs, avg.rs) + " | " +
           Cells(rt, avg.rt) + " | " + Cells(sr, avg.sr) + " |\n";
  }
  return out;
}

}  // namespace t2m::sim
