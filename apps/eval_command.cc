// `tac2motion eval`: the paper's RS/RT/SR table for a trained policy or a
// model-based controller, per lid shape and on average, plus CSV.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/eval_length.h"
#include "apps/output_paths.h"
#include "common/atomic_file.h"
#include "common/request_limits.h"
#include "sim/eval/eval_tables.h"
#include "sim/eval/evaluator.h"
#include "sim/eval/robustness_suite.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

struct EvalOptions {
  ControllerChoice choice;
  std::string config;
  std::vector<std::string> overrides;
  std::string lids;  // "" = every shape (or --set lid.shape's)
  std::string csv;
  std::string trace;  // per-step lid rotation CSV
  std::string suite;  // a bands file, or "robustness" (the shipped one)
  sim::EvalParams eval;
};

// "robustness" is the shipped suite; relative paths are tried from the
// working directory, then from the source tree this binary was built from.
// "robustness" is the suite of the env's task version (its training ranges
// differ); anything else is a band file.
std::string ResolveSuite(const std::string& suite, int task_version) {
  std::string path = suite;
  if (suite == "robustness")
    path = task_version == 1 ? "configs/robustness/bands.yaml"
                             : "configs/robustness/bands_v" +
                                   std::to_string(task_version) + ".yaml";
  if (path.empty() || path[0] == '/' || std::filesystem::exists(path))
    return path;
  const std::string in_source = std::string(T2M_SOURCE_DIR) + "/" + path;
  return std::filesystem::exists(in_source) ? in_source : path;
}

// Every band on every lid; one table and, with --csv, one CSV.
void RunSuite(const EvalOptions& o, const std::vector<std::string>& shapes) {
  const int task_version =
      EnvParamsFor(o.choice, o.config, o.overrides, shapes.front())
          .task_version;
  const std::vector<sim::RobustnessBand> bands =
      sim::LoadRobustnessSuite(ResolveSuite(o.suite, task_version));
  std::vector<sim::BandResult> results;
  std::vector<std::string> skipped;
  double policy_dt = 0;
  for (const std::string& shape : shapes)
    for (const sim::RobustnessBand& band : bands) {
      std::vector<std::string> overrides = o.overrides;
      overrides.insert(overrides.end(), band.overrides.begin(),
                       band.overrides.end());
      const sim::EnvAssembly env(
          EnvParamsFor(o.choice, o.config, overrides, shape));
      policy_dt = env.params().PolicyDt();
      sim::ControllerFactory factory;
      try {
        factory =
            MakeControllerFactory(o.choice, env, 1.0 / policy_dt, kUseEval);
      } catch (const std::runtime_error& e) {
        // A model-based controller whose gait NLP fails on this band's
        // physics: the band is reported skipped, the others still run.
        std::printf(
            "  %s, %s: skipped, the controller could not be built "
            "(%s)\n",
            shape.c_str(), band.name.c_str(), e.what());
        skipped.push_back(shape + ", " + band.name);
        continue;
      }
      results.push_back({band, sim::Evaluate(env, factory, o.eval)});
      const sim::EvalResult& r = results.back().result;
      std::printf("  %s, %s: SR %.2f, RS %.4f rad/step\n", shape.c_str(),
                  band.name.c_str(), r.sr.mean, r.rs.mean);
    }
  std::printf("\n%s (%d agents x %s per band, seed %llu)\n\n%s",
              ControllerLabel(o.choice).c_str(), o.eval.agents,
              EvalLengthText(o.eval).c_str(),
              static_cast<unsigned long long>(o.eval.seed),
              sim::FormatRobustnessTable(results, policy_dt).c_str());
  if (!skipped.empty()) {
    std::printf("%zu band(s) skipped, not in the table:", skipped.size());
    for (const std::string& s : skipped) std::printf(" [%s]", s.c_str());
    std::printf("\n");
  }
  if (!o.csv.empty()) {
    common::WriteFileAtomically(o.csv,
                                sim::FormatRobustnessCsv(results, policy_dt));
    std::printf("wrote %s\n", o.csv.c_str());
  }
}

void RunEval(const EvalOptions& o) {
  CheckOutputs({{"--csv", o.csv}, {"--trace", o.trace}},
               {{"--policy", o.choice.policy},
                {"--config", o.config},
                {"--suite", o.suite},
                {"--trajectory", o.choice.trajectory}});
  // Every shape is checked before the first is evaluated.
  std::vector<std::string> shapes;
  for (sim::LidShape shape :
       sim::ParseLidShapeList(LidListFor(o.lids, o.overrides), "--lid"))
    shapes.push_back(sim::LidShapeName(shape));
  if (!o.suite.empty() && !o.trace.empty())
    throw std::invalid_argument("--trace: one evaluation only, not a --suite");
  if (!o.suite.empty()) return RunSuite(o, shapes);
  std::vector<sim::EvalResult> results;
  for (const std::string& shape : shapes) {
    const sim::EnvAssembly env(
        EnvParamsFor(o.choice, o.config, o.overrides, shape));
    const double rate = env.params().PolicyRate();
    const sim::ControllerFactory factory =
        MakeControllerFactory(o.choice, env, rate, kUseEval);
    results.push_back(sim::Evaluate(env, factory, o.eval));
    const sim::EvalResult& r = results.back();
    std::printf(
        "  %s: fingers in contact %.2f ± %.2f, deepest hand-lid penetration "
        "%.1f ± %.1f mm\n",
        shape.c_str(), r.fingers_in_contact.mean, r.fingers_in_contact.std,
        1e3 * r.deepest_penetration.mean, 1e3 * r.deepest_penetration.std);
    std::printf(
        "evaluated %s on task v%d: %d agents x %d steps (%.1f s at %.0f Hz)\n",
        shape.c_str(), r.task_version, o.eval.agents, r.steps, r.steps / rate,
        rate);
  }
  const std::string method = ControllerLabel(o.choice);
  std::printf("\n%s", sim::FormatPaperTable({method}, {results}).c_str());
  if (!o.csv.empty()) {
    common::WriteFileAtomically(o.csv, sim::FormatEvalCsv({method}, {results}));
    std::printf("wrote %s\n", o.csv.c_str());
  }
  if (!o.trace.empty()) {
    common::WriteFileAtomically(o.trace, sim::FormatTraceCsv(results));
    std::printf("wrote %s\n", o.trace.c_str());
  }
}

}  // namespace

void RegisterEvalCommands(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand(
      "eval", "RS / RT / SR of a controller (paper's table)");
  AddControllerOptions(*eval, o->choice, kUseEval);
  eval->add_option("--config", o->config,
                   "env config (default: a policy's own training config)");
  eval->add_option("--set", o->overrides, "env override key=value");
  eval->add_option("--lid", o->lids,
                   "comma-separated shapes from " + sim::LidShapeChoices() +
                       " (default: all, or the one --set lid.shape= names)")
      ->check(NonEmpty());
  eval->add_option("--agents", o->eval.agents, "agents per shape")
      ->check(CLI::Range(1, common::kMaxAgents));
  AddEvalLengthOptions(*eval, o->eval);
  eval->add_option("--seed", o->eval.seed, "evaluation seed")->check(Seed());
  eval->add_option("--threads", o->eval.threads, "worker threads")
      ->check(CLI::Range(1, common::kMaxThreads));
  eval->add_option("--csv", o->csv, "write the results as CSV")
      ->check(NonEmpty());
  eval->add_option("--trace", o->trace,
                   "write every agent's lid rotation per step as CSV")
      ->check(NonEmpty());
  eval->add_option("--suite", o->suite,
                   "evaluate on every band of a robustness suite: a bands "
                   "YAML, or 'robustness' (the task version's shipped bands)")
      ->check(NonEmpty());
  eval->callback([o] { RunEval(*o); });
}

}  // namespace t2m::apps
