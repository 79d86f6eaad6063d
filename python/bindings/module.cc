// The compiled half of `import tac2motion` (tac2motion/_core.so). C++
// exceptions become Python ones with the same one-line message:
// std::invalid_argument → ValueError, std::runtime_error → RuntimeError.
#include <pybind11/pybind11.h>

#include "rl/policy_file.h"
#include "rl/tactile_encoder_factory.h"

namespace t2m::python {

namespace py = pybind11;

void BindBatchedEnv(py::module_& m);
void BindEvaluate(py::module_& m);
void BindPolicy(py::module_& m);

}  // namespace t2m::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "tac2motion: the batched lid-twisting env, evaluation, policies";
  m.attr("__version__") = t2m::rl::ToolkitVersion();
  m.attr("source_dir") = T2M_SOURCE_DIR;
  // As the program does: configs may name a pretrained (libtorch) encoder.
  t2m::rl::ProvideLearnedTactileEncoders();
  t2m::python::BindBatchedEnv(m);
  t2m::python::BindEvaluate(m);
  t2m::python::BindPolicy(m);
}
