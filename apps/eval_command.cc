// `tac2motion eval`: the paper's RS/RT/SR table for a trained policy or a
// model-based controller, per lid shape and on average, plus CSV.
#include <cstdio>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "apps/output_paths.h"
#include "common/atomic_file.h"
#include "sim/eval/eval_tables.h"
#include "sim/eval/evaluator.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

struct EvalOptions {
  ControllerChoice choice;
  std::string config;
  std::vector<std::string> overrides;
  std::string lids = sim::AllLidShapesList();
  std::string csv;
  sim::EvalParams eval;
};

void RunEval(const EvalOptions& o) {
  CheckWritableFile(o.csv);
  // Every shape is checked before the first is evaluated.
  std::vector<std::string> shapes;
  for (sim::LidShape shape : sim::ParseLidShapeList(o.lids, "--lid"))
    shapes.push_back(sim::LidShapeName(shape));
  std::vector<sim::EvalResult> results;
  for (const std::string& shape : shapes) {
    const sim::EnvAssembly env(
        EnvParamsFor(o.choice, o.config, o.overrides, shape));
    const double rate = 1.0 / env.params().PolicyDt();
    const sim::ControllerFactory factory =
        MakeControllerFactory(o.choice, env, rate, kUseEval);
    results.push_back(sim::Evaluate(env, factory, o.eval));
    const sim::EvalResult& r = results.back();
    std::printf(
        "  %s: fingers in contact %.2f ± %.2f, deepest hand-lid penetration "
        "%.1f ± %.1f mm\n",
        shape.c_str(), r.fingers_in_contact.mean, r.fingers_in_contact.std,
        1e3 * r.deepest_penetration.mean, 1e3 * r.deepest_penetration.std);
    std::printf("evaluated %s: %d agents x %d steps\n", shape.c_str(),
                o.eval.agents, o.eval.steps);
  }
  const std::string method = ControllerLabel(o.choice);
  std::printf("\n%s", sim::FormatPaperTable({method}, {results}).c_str());
  if (!o.csv.empty()) {
    common::WriteFileAtomically(o.csv, sim::FormatEvalCsv({method}, {results}));
    std::printf("wrote %s\n", o.csv.c_str());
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
                   "comma-separated shapes from " + sim::LidShapeChoices());
  eval->add_option("--agents", o->eval.agents, "agents per shape")
      ->check(CLI::Range(1, 100000));
  eval->add_option("--steps", o->eval.steps, "policy steps per agent")
      ->check(CLI::Range(1, 1000000));
  eval->add_option("--seed", o->eval.seed, "evaluation seed")->check(Seed());
  eval->add_option("--threads", o->eval.threads, "worker threads")
      ->check(CLI::Range(1, 256));
  eval->add_option("--csv", o->csv, "write the results as CSV");
  eval->callback([o] { RunEval(*o); });
}

}  // namespace t2m::apps
