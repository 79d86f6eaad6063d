// `tac2motion compare`: one evaluator, one randomization, the same seeds
// for every method (the model-based gait controller and the trained
// policies), written as the paper's table (markdown + CSV) beside the
// paper's numbers, plus the methods' training curves in one CSV.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/eval_length.h"
#include "apps/method_spec.h"
#include "apps/output_paths.h"
#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/input_file.h"
#include "common/request_limits.h"
#include "sim/eval/eval_tables.h"
#include "sim/eval/evaluator.h"
#include "sim/eval/paper_results.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

namespace fs = std::filesystem;

// The paper's table as data; relative paths are tried from the working
// directory, then from the source tree this binary was built from.
std::string ResolvePaperResults(const std::string& path) {
  if (path.empty() || path[0] == '/' || fs::exists(path)) return path;
  const std::string in_source = std::string(T2M_SOURCE_DIR) + "/" + path;
  return fs::exists(in_source) ? in_source : path;
}

struct Method {
  std::string name;
  ControllerChoice choice;
  std::string config;  // the method's own env config ("" = --config)
};

struct CompareOptions {
  std::string lids;                  // "" = every shape (or --set lid.shape's)
  std::vector<std::string> methods;  // "name=policy.pt" or "name=gait"
  std::string config = sim::LidShapeRegistry().front().default_config;
  std::vector<std::string> overrides;
  std::vector<std::string> planner_settings;  // for the sampling methods
  std::string out = "runs/compare";
  std::string paper = "benchmarks/paper_results.csv";
  sim::EvalParams eval;
};

// The default line-up; trained policies that are not there are skipped.
std::vector<std::string> DefaultMethods() {
  return {"Gait (model-based)=gait",
          "MPC (model-based closed loop)=mpc",
          "Sampling MPC (model-based on MuJoCo)=sampling",
          "Baseline=models/baseline_cylinder.pt@configs/baseline_cylinder.yaml",
          "CPR+RR=models/cpr_rr_cylinder.pt",
          "CRR+RR=models/crr_rr_cylinder.pt",
          "Tac2Motion=models/tac2motion_cylinder.pt",
          "Tac2Motion + gait warm start=models/tac2motion_warm_cylinder.pt"};
}

// `{lid}` in a method's policy or config stands for the shape evaluated:
// "Hybrid=models/tac2motion_hybrid_{lid}.pt" runs each shape's own policy.
constexpr char kLidPlaceholder[] = "{lid}";

std::string ForLid(std::string text, const std::string& shape) {
  for (size_t at = text.find(kLidPlaceholder); at != std::string::npos;
       at = text.find(kLidPlaceholder, at + shape.size()))
    text.replace(at, sizeof(kLidPlaceholder) - 1, shape);
  return text;
}

bool IsRegisteredController(const std::string& name) {
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.name == name && (e.uses & kUseEval)) return true;
  return false;
}

// `defaults`: the built-in line-up, whose untrained policies are skipped;
// a method the user names must exist.
std::vector<Method> ParseMethods(const std::vector<std::string>& specs,
                                 bool defaults,
                                 const std::vector<std::string>& shapes) {
  std::vector<Method> methods;
  for (const std::string& spec : specs) {
    const MethodSpec parsed = ParseMethodSpec(spec);
    Method m;
    m.name = parsed.name;
    m.config = parsed.config;
    const std::string& what = parsed.target;
    for (const Method& seen : methods)
      if (seen.name == m.name)
        throw std::invalid_argument("--method: the name '" + m.name +
                                    "' is given twice");
    // The first shape whose file is missing ("" when all are there).
    std::string missing;
    for (const std::string& shape : shapes)
      if (missing.empty() && !fs::exists(ForLid(what, shape)))
        missing = ForLid(what, shape);
    if (IsRegisteredController(what)) {
      m.choice.controller = what;
    } else if (!defaults && !missing.empty()) {
      std::string error = "--method '" + spec;
      error += "': '" + missing;
      error += "' is neither a policy file nor a controller (";
      throw std::invalid_argument(error + ControllerChoices(kUseEval) + ")");
    } else if (!missing.empty()) {
      std::printf(
          "skipping %s: %s not found (train it, e.g. with "
          "benchmarks/train_compare.sh)\n",
          m.name.c_str(), missing.c_str());
      continue;
    } else {
      m.choice.policy = what;
    }
    for (const std::string& shape : shapes)
      if (!m.config.empty())
        common::RequireRegularFile(ForLid(m.config, shape), "config");
    methods.push_back(m);
  }
  return methods;
}

// env_steps, rs and success of each policy's run (its metrics.csv; of the
// first shape's policy for a per-shape method). Rows of a resumed run's
// older sessions (fewer columns) are kept.
std::string Curves(const std::vector<Method>& methods,
                   const std::string& first_shape) {
  std::string out = "method,env_steps,rs,episodes_done,episodes_revolved\n";
  for (const Method& m : methods) {
    if (m.choice.policy.empty()) continue;
    const fs::path policy = ForLid(m.choice.policy, first_shape);
    // A committed policy keeps its curve beside it (models/x.metrics.csv);
    // a run folder has runs/x/metrics.csv.
    fs::path metrics = fs::path(policy).replace_extension(".metrics.csv");
    if (!fs::exists(metrics)) metrics = policy.parent_path() / "metrics.csv";
    if (!fs::is_regular_file(metrics)) continue;
    const common::CsvTable t =
        common::ReadCsvFile(metrics.string(), "training log");
    const int steps = t.Column("env_steps"), rs = t.Column("rs"),
              done = t.Column("episodes_done"),
              revolved = t.Column("episodes_revolved");
    if (steps < 0 || rs < 0) continue;
    for (const auto& cells : t.rows)
      out += m.name + "," + cells[steps] + "," + cells[rs] + "," +
             (done >= 0 ? cells[done] : "") + "," +
             (revolved >= 0 ? cells[revolved] : "") + "\n";
  }
  return out;
}

void RunCompare(const CompareOptions& o) {
  std::vector<std::string> shapes;  // all checked before the first runs
  for (sim::LidShape shape :
       sim::ParseLidShapeList(LidListFor(o.lids, o.overrides), "--lid"))
    shapes.push_back(sim::LidShapeName(shape));
  const std::vector<Method> methods =
      o.methods.empty() ? ParseMethods(DefaultMethods(), true, shapes)
                        : ParseMethods(o.methods, false, shapes);
  if (methods.empty()) throw std::invalid_argument("compare: no method to run");
  // Read before the first evaluation: a bad file fails in a second.
  const std::vector<sim::PaperResult> paper =
      sim::ReadPaperResults(ResolvePaperResults(o.paper));
  CheckWritableFolder(o.out);
  std::vector<NamedPath> inputs = {{"--config", o.config},
                                   {"--paper", ResolvePaperResults(o.paper)}};
  for (const Method& m : methods)
    for (const std::string& shape : shapes)
      inputs.push_back({"--method " + m.name, ForLid(m.choice.policy, shape)});
  CheckOutputs({{"--out's compare.md", o.out + "/compare.md"},
                {"--out's compare.csv", o.out + "/compare.csv"},
                {"--out's curves.csv", o.out + "/curves.csv"}},
               inputs);
  std::vector<std::string> names;
  std::vector<std::vector<sim::EvalResult>> results;
  for (const Method& m : methods) {
    names.push_back(m.name);
    results.emplace_back();
    for (const std::string& shape : shapes) {
      // A policy runs in its own training config unless @config names one;
      // the model-based methods in --config.
      const std::string config =
          !m.config.empty() ? ForLid(m.config, shape)
                            : (m.choice.policy.empty() ? o.config : "");
      ControllerChoice choice = m.choice;
      choice.policy = ForLid(choice.policy, shape);
      if (choice.controller == "sampling")
        choice.planner_settings = o.planner_settings;
      const sim::EnvAssembly env(
          EnvParamsFor(choice, config, o.overrides, shape));
      const double rate = env.params().PolicyRate();
      results.back().push_back(sim::Evaluate(
          env, MakeControllerFactory(choice, env, rate, kUseEval), o.eval));
      std::printf("  %s on %s: RS %.4f, SR %.2f\n", m.name.c_str(),
                  shape.c_str(), results.back().back().rs.mean,
                  results.back().back().sr.mean);
    }
  }
  fs::create_directories(o.out);
  char setup[300];
  std::snprintf(setup, sizeof(setup),
                "%d agents per shape, %s, seed %llu, config %s "
                "(training randomization)",
                o.eval.agents, EvalLengthText(o.eval).c_str(),
                static_cast<unsigned long long>(o.eval.seed), o.config.c_str());
  const std::string table = sim::FormatPaperTable(names, results);
  const std::string markdown =
      "# Comparison\n\nThis toolkit, " + std::string(setup) + ":\n\n" + table +
      "\nThe paper (" + o.paper + "):\n\n" + sim::FormatPaperResults(paper);
  common::WriteFileAtomically(o.out + "/compare.md", markdown);
  common::WriteFileAtomically(o.out + "/compare.csv",
                              sim::FormatEvalCsv(names, results));
  common::WriteFileAtomically(o.out + "/curves.csv",
                              Curves(methods, shapes.front()));
  std::printf("\n%s\nwrote %s/compare.md, %s/compare.csv, %s/curves.csv\n",
              table.c_str(), o.out.c_str(), o.out.c_str(), o.out.c_str());
}

}  // namespace

void RegisterCompareCommands(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "model-based vs learned controllers on the paper's metrics");
  cmd->add_option("--lid", o->lids,
                  "comma-separated shapes from " + sim::LidShapeChoices())
      ->check(NonEmpty());
  cmd->add_option(
      "--method", o->methods,
      "name=policy.pt[@config.yaml] or name=<" + ControllerChoices(kUseEval) +
          "> (repeatable; @config evaluates that method in its own env; "
          "{lid} in either stands for the shape evaluated; "
          "default: gait, mpc, baseline, CPR+RR, CRR+RR, Tac2Motion, "
          "warm-started from models/)");
  cmd->add_option("--config", o->config, "env config for every method");
  cmd->add_option("--set", o->overrides, "env override key=value");
  cmd->add_option("--agents", o->eval.agents, "agents per shape")
      ->check(CLI::Range(1, common::kMaxAgents));
  AddEvalLengthOptions(*cmd, o->eval);
  cmd->add_option("--seed", o->eval.seed, "evaluation seed (all methods)")
      ->check(Seed());
  cmd->add_option("--threads", o->eval.threads, "worker threads")
      ->check(CLI::Range(1, common::kMaxThreads));
  cmd->add_option("--out", o->out, "output folder");
  cmd->add_option("--planner-set", o->planner_settings,
                  "key=value for the sampling MPC's methods (docs/config.md)");
  cmd->add_option("--paper", o->paper,
                  "the paper's results (CSV: method,shape,rs,rt,sr)");
  cmd->callback([o] { RunCompare(*o); });
}

}  // namespace t2m::apps
