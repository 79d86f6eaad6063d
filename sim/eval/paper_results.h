// The paper's results table (Tac2Motion, IsaacGym, trained per shape) as
// data: benchmarks/paper_results.csv, one row per method and shape with
// RS [rad/step], RT [s/rev] and SR, and the paper's own "avg" row per method
// (as printed: it is not always the mean of the printed cells, e.g. CRR+RR
// SR 0.32 against a mean of 0.327). `compare` prints it beside its own
// table; the notebooks and the README read the same file.
#ifndef T2M_SIM_EVAL_PAPER_RESULTS_H_
#define T2M_SIM_EVAL_PAPER_RESULTS_H_

#include <string>
#include <vector>

namespace t2m::sim {

struct PaperResult {
  std::string method;  // "Baseline", "Tac2Motion", "CPR+RR", "CRR+RR"
  std::string shape;   // cylinder | square | hexagon | avg
  double rs = 0;       // rad/step
  double rt = 0;       // s/rev
  double sr = 0;       // fraction
};

// Parses the CSV (header method,shape,rs,rt,sr); throws naming `source`
// and the line for a missing column, a bad number or a negative value.
std::vector<PaperResult> ParsePaperResults(const std::string& text,
                                           const std::string& source);
std::vector<PaperResult> ReadPaperResults(const std::string& path);

// Markdown in the paper's layout: one row per method (in file order),
// "cyl / sq / hex / avg" for each metric; the avg cell is the file's avg row,
// or the mean over the shapes when the file has none.
std::string FormatPaperResults(const std::vector<PaperResult>& results);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_PAPER_RESULTS_H_
