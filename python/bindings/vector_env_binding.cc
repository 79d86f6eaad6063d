// tac2motion._core.BatchedEnv: sim::BatchedEnv for Python. Its buffers are
// handed out as read-only numpy views (no copy); Step() runs with the GIL
// released on the env's own thread pool. Auto-reset and timeouts are the
// C++ trainer's: a done env's row already holds the next episode's first
// observation, and final_obs/final_state hold the last one.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/controller_choice.h"
#include "python/bindings/array_views.h"
#include "sim/task/env_assembly.h"
#include "sim/task/reward.h"

namespace t2m::python {
namespace {

class PyBatchedEnv {
 public:
  PyBatchedEnv(const std::string& config, const py::object& overrides,
               const std::string& policy, int num_envs, int num_threads,
               uint64_t seed) {
    if (num_envs < 1 || num_threads < 1)
      throw std::invalid_argument(
          "num_envs and num_threads must be >= 1, got " +
          std::to_string(num_envs) + " and " + std::to_string(num_threads));
    apps::ControllerChoice choice;
    choice.policy = policy;
    assembly_ = std::make_unique<sim::EnvAssembly>(
        apps::EnvParamsFor(choice, config, OverrideList(overrides), ""));
    batch_ = assembly_->MakeBatch(num_envs, num_threads, seed);
    for (const sim::WeightedTerm& t :
         sim::VariantTerms(assembly_->params().reward.variant))
      terms_.push_back(t.term);
  }

  void Reset(uint64_t seed) {
    py::gil_scoped_release release;
    batch_->Reset(seed);
  }

  void Step(const FloatArray& actions) {
    RequireMatrix(actions, batch_->size(), batch_->action_dim(), "actions");
    py::gil_scoped_release release;
    batch_->Step(actions.data());
  }

  int size() const { return batch_->size(); }
  const sim::ObservationLayout& layout() const { return batch_->layout(); }
  const sim::BatchBuffers& buffers() const { return batch_->buffers(); }
  const sim::BatchedEnv& batch() const { return *batch_; }
  const sim::EnvParams& params() const { return assembly_->params(); }

  std::vector<std::string> TermNames() const {
    std::vector<std::string> names;
    for (sim::RewardTerm t : terms_) names.push_back(sim::RewardTermName(t));
    return names;
  }

  // {name: [N] weighted term} for the variant's terms (a copy: the
  // buffer is [N × all terms], one column each).
  py::dict RewardTerms() const {
    py::dict out;
    const int n = size();
    for (sim::RewardTerm t : terms_) {
      py::array_t<float> column(n);
      float* c = column.mutable_data();
      for (int i = 0; i < n; ++i)
        c[i] = buffers().reward_terms[i * sim::kNumRewardTerms + t];
      out[sim::RewardTermName(t)] = column;
    }
    return out;
  }

  // The finished episode of env i (valid where it is done).
  py::dict FinishedEpisode(int i) const {
    if (i < 0 || i >= size())
      throw py::index_error("env " + std::to_string(i) + " of " +
                            std::to_string(size()));
    const sim::EpisodeMetrics& m = batch_->finished_metrics(i);
    py::dict out;
    out["steps"] = m.steps;
    out["lid_rotation"] = m.lid_rotation;
    out["first_revolution_time"] = m.first_revolution_time;
    out["return"] = m.return_sum;
    return out;
  }

 private:
  std::unique_ptr<sim::EnvAssembly> assembly_;
  std::unique_ptr<sim::BatchedEnv> batch_;
  std::vector<sim::RewardTerm> terms_;
};

enum class Buffer { kObs, kState, kFinalObs, kFinalState, kReward, kLidDelta };

// A read-only view of one of the batch's float buffers, owned by `self`.
py::array View(const py::object& self, Buffer which) {
  const PyBatchedEnv& e = self.cast<const PyBatchedEnv&>();
  const sim::BatchBuffers& b = e.buffers();
  const int obs = e.layout().obs_dim, state = e.layout().state_dim;
  switch (which) {
    case Buffer::kObs:
      return FloatView(b.obs.data(), e.size(), obs, self);
    case Buffer::kState:
      return FloatView(b.state.data(), e.size(), state, self);
    case Buffer::kFinalObs:
      return FloatView(b.final_obs.data(), e.size(), obs, self);
    case Buffer::kFinalState:
      return FloatView(b.final_state.data(), e.size(), state, self);
    case Buffer::kReward:
      return FloatView(b.reward.data(), e.size(), 0, self);
    case Buffer::kLidDelta:
      return FloatView(b.lid_delta.data(), e.size(), 0, self);
  }
  throw std::logic_error("unknown buffer");
}

}  // namespace

void BindBatchedEnv(py::module_& m) {
  using Env = PyBatchedEnv;
  py::class_<Env>(m, "BatchedEnv",
                  "N lid-twisting envs (sim::BatchedEnv); see "
                  "tac2motion.VectorEnv for the Gymnasium-style interface")
      .def(py::init<const std::string&, const py::object&, const std::string&,
                    int, int, uint64_t>(),
           py::arg("config") = "", py::arg("overrides") = py::none(),
           py::arg("policy") = "", py::arg("num_envs") = 8,
           py::arg("num_threads") = 2, py::arg("seed") = 0)
      .def("reset", &Env::Reset, py::arg("seed"))
      .def("step", &Env::Step, py::arg("actions"))
      .def_property_readonly("num_envs", &Env::size)
      .def_property_readonly("obs_dim",
                             [](const Env& e) { return e.layout().obs_dim; })
      .def_property_readonly("state_dim",
                             [](const Env& e) { return e.layout().state_dim; })
      .def_property_readonly(
          "action_dim", [](const Env& e) { return e.batch().action_dim(); })
      .def_property_readonly("policy_dt",
                             [](const Env& e) { return e.params().PolicyDt(); })
      .def_property_readonly(
          "max_episode_steps",
          [](const Env& e) { return e.params().MaxEpisodeSteps(); })
      .def_property_readonly("layout",
                             [](const Env& e) { return e.layout().Describe(); })
      .def_property_readonly("reward_term_names", &Env::TermNames)
      .def_property_readonly(
          "physics_resets",
          [](const Env& e) { return e.batch().info().physics_resets; })
      .def_property_readonly(
          "episodes", [](const Env& e) { return e.batch().info().episodes; })
      .def("obs", [](const py::object& s) { return View(s, Buffer::kObs); })
      .def("state", [](const py::object& s) { return View(s, Buffer::kState); })
      .def("final_obs",
           [](const py::object& s) { return View(s, Buffer::kFinalObs); })
      .def("final_state",
           [](const py::object& s) { return View(s, Buffer::kFinalState); })
      .def("reward",
           [](const py::object& s) { return View(s, Buffer::kReward); })
      .def("lid_delta",
           [](const py::object& s) { return View(s, Buffer::kLidDelta); })
      .def("terminated",
           [](const py::object& s) {
             const Env& e = s.cast<const Env&>();
             return FlagView(e.buffers().terminated.data(), e.size(), s);
           })
      .def("truncated",
           [](const py::object& s) {
             const Env& e = s.cast<const Env&>();
             return FlagView(e.buffers().truncated.data(), e.size(), s);
           })
      .def("reward_terms", &Env::RewardTerms)
      .def("finished_episode", &Env::FinishedEpisode, py::arg("env"));
}

}  // namespace t2m::python
