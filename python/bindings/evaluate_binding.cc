// tac2motion._core.evaluate: the paper's RS/RT/SR evaluation (what `eval`
// prints) as a dict, for a policy file or a registered controller, run with
// the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "apps/controller_choice.h"
#include "apps/controllers/controller_registry.h"
#include "python/bindings/array_views.h"
#include "sim/eval/evaluator.h"
#include "sim/scene/lid_shape.h"
#include "sim/task/env_assembly.h"

namespace t2m::python {
namespace {

py::dict Summary(const sim::MetricSummary& s) {
  py::dict d;
  d["mean"] = s.mean;
  d["std"] = s.std;
  d["count"] = s.count;
  d["of"] = s.of;
  return d;
}

py::dict ResultDict(const sim::EvalResult& r, bool trace) {
  py::dict d;
  d["rs"] = Summary(r.rs);
  d["rt"] = Summary(r.rt);
  d["sr"] = Summary(r.sr);
  d["rs_per_s"] = r.RsPerSecond();
  d["fingers_in_contact"] = Summary(r.fingers_in_contact);
  d["deepest_penetration"] = Summary(r.deepest_penetration);
  d["policy_dt"] = r.policy_dt;
  d["agents"] = static_cast<int>(r.agents.size());
  if (trace && !r.agents.empty()) {
    // [agents × steps] rad; agents that ended early repeat their last value.
    const int steps = static_cast<int>(r.agents[0].lid_rotation.size());
    py::array_t<double> rotation({static_cast<int>(r.agents.size()), steps});
    double* out = rotation.mutable_data();
    for (size_t a = 0; a < r.agents.size(); ++a) {
      const std::vector<double>& t = r.agents[a].lid_rotation;
      for (int s = 0; s < steps; ++s)
        out[a * steps + s] =
            t.empty() ? 0.0 : t[std::min<size_t>(s, t.size() - 1)];
    }
    d["lid_rotation"] = rotation;
  }
  return d;
}

py::dict Evaluate(const std::string& policy, const std::string& controller,
                  const std::string& trajectory, const std::string& config,
                  const py::object& overrides_object, const std::string& lids,
                  int agents, int steps, uint64_t seed, int threads,
                  bool trace) {
  if (policy.empty() == controller.empty())
    throw std::invalid_argument(
        "evaluate: give exactly one of policy='file.pt' or controller=" +
        apps::ControllerChoices(apps::kUseEval));
  if (agents < 1 || steps < 1 || threads < 1)
    throw std::invalid_argument(
        "evaluate: agents, steps and threads must be "
        ">= 1");
  apps::ControllerChoice choice;
  choice.policy = policy;
  choice.controller = controller;
  choice.trajectory = trajectory;
  const std::vector<std::string> overrides = OverrideList(overrides_object);
  std::vector<std::string> shapes;
  for (sim::LidShape shape :
       sim::ParseLidShapeList(apps::LidListFor(lids, overrides), "lids"))
    shapes.push_back(sim::LidShapeName(shape));
  sim::EvalParams eval;
  eval.agents = agents;
  eval.steps = steps;
  eval.seed = seed;
  eval.threads = threads;

  std::vector<sim::EvalResult> results;
  {
    py::gil_scoped_release release;
    for (const std::string& shape : shapes) {
      const sim::EnvAssembly env(
          apps::EnvParamsFor(choice, config, overrides, shape));
      const sim::ControllerFactory factory = apps::MakeControllerFactory(
          choice, env, env.params().PolicyRate(), apps::kUseEval);
      results.push_back(sim::Evaluate(env, factory, eval));
    }
  }
  py::dict out, by_lid;
  out["method"] = apps::ControllerLabel(choice);
  out["agents"] = agents;
  out["steps"] = steps;
  out["seed"] = seed;
  for (size_t i = 0; i < shapes.size(); ++i)
    by_lid[py::str(shapes[i])] = ResultDict(results[i], trace);
  out["lids"] = by_lid;
  return out;
}

}  // namespace

void BindEvaluate(py::module_& m) {
  m.def("evaluate", &Evaluate,
        "RS (rad/step), RT (s) and SR per lid shape, as `tac2motion eval`",
        py::arg("policy") = "", py::arg("controller") = "",
        py::arg("trajectory") = "", py::arg("config") = "",
        py::arg("overrides") = py::none(), py::arg("lids") = "",
        py::arg("agents") = 20, py::arg("steps") = 600, py::arg("seed") = 20240,
        py::arg("threads") = 2, py::arg("trace") = false);
  m.def(
      "controllers",
      [] {
        std::vector<std::string> names;
        for (const apps::ControllerEntry& e : apps::ControllerRegistry())
          if (e.uses & apps::kUseEval) names.push_back(e.name);
        return names;
      },
      "the controller names evaluate() accepts");
}

}  // namespace t2m::python
