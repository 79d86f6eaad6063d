// tac2motion._core.Policy: a policy file's deterministic action (the C++
// inference every command runs: normalizer, clip, actor mean, [-1, 1]) on
// numpy observations, one row or a batch (one forward pass).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "python/bindings/array_views.h"
#include "rl/policy_controller.h"
#include "rl/policy_file.h"

namespace t2m::python {
namespace {

class PyPolicy {
 public:
  explicit PyPolicy(const std::string& path)
      : info_(rl::ReadPolicyFile(path)),
        controller_(std::make_unique<rl::PolicyController>(path)) {}

  // obs: [obs_dim] or [N × obs_dim] → float32 actions of the same rank.
  py::array_t<float> Act(FloatArray obs) {
    if (obs.ndim() != 1 && obs.ndim() != 2)
      throw py::value_error("obs: expected [obs_dim] or [N, obs_dim], got " +
                            std::to_string(obs.ndim()) + "-d");
    const bool single = obs.ndim() == 1;
    const int n = single ? 1 : static_cast<int>(obs.shape(0));
    const FloatArray rows =
        single ? FloatArray::ensure(
                     obs.reshape(std::vector<py::ssize_t>{1, obs.shape(0)}))
               : obs;
    RequireMatrix(rows, n, controller_->obs_dim(), "obs");
    const int a = info_.action_dim;
    py::array_t<float> actions(std::vector<py::ssize_t>{n, a});
    float* out = actions.mutable_data();
    if (n > 0) {
      py::gil_scoped_release release;
      controller_->ActBatch(rows.data(), n, out);
    }
    if (single) return actions.reshape({static_cast<py::ssize_t>(a)});
    return actions;
  }

  const rl::PolicyFileInfo& info() const { return info_; }

 private:
  rl::PolicyFileInfo info_;
  std::unique_ptr<rl::PolicyController> controller_;
};

}  // namespace

void BindPolicy(py::module_& m) {
  py::class_<PyPolicy>(m, "Policy",
                       "a trained policy file (policy.pt or checkpoint.pt)")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("act", &PyPolicy::Act, py::arg("obs"),
           "deterministic actions in [-1, 1] for [obs_dim] or [N, obs_dim]")
      .def("__call__", &PyPolicy::Act, py::arg("obs"))
      .def_property_readonly("obs_dim",
                             [](const PyPolicy& p) { return p.info().obs_dim; })
      .def_property_readonly(
          "action_dim", [](const PyPolicy& p) { return p.info().action_dim; })
      .def_property_readonly(
          "iteration", [](const PyPolicy& p) { return p.info().iteration; })
      .def_property_readonly(
          "env_steps", [](const PyPolicy& p) { return p.info().env_steps; })
      .def_property_readonly(
          "obs_clip", [](const PyPolicy& p) { return p.info().obs_clip; })
      .def_property_readonly(
          "config_yaml",
          [](const PyPolicy& p) { return p.info().metadata.env_config; })
      .def_property_readonly("toolkit_version", [](const PyPolicy& p) {
        return p.info().metadata.toolkit_version;
      });
}

}  // namespace t2m::python
