#include "python/bindings/array_views.h"

#include <cmath>
#include <stdexcept>

namespace t2m::python {
namespace {

std::string ShapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i)
    text += (i ? ", " : "") + std::to_string(array.shape(i));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

py::array ReadOnly(py::array array) {
  // numpy's own flag: a write through the view raises instead of silently
  // changing what the env holds.
  py::detail::array_proxy(array.ptr())->flags &=
      ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

}  // namespace

py::array FloatView(const float* data, int rows, int cols, py::handle owner) {
  if (cols == 0)
    return ReadOnly(py::array_t<float>({rows}, {sizeof(float)}, data, owner));
  return ReadOnly(py::array_t<float>(
      {rows, cols}, {cols * sizeof(float), sizeof(float)}, data, owner));
}

py::array FlagView(const uint8_t* data, int rows, py::handle owner) {
  return ReadOnly(
      py::array(py::dtype("bool"), {rows}, {sizeof(uint8_t)}, data, owner));
}

void RequireMatrix(const FloatArray& array, int rows, int cols,
                   const std::string& what) {
  if (array.ndim() != 2 || array.shape(0) != rows || array.shape(1) != cols)
    throw std::invalid_argument(
        what + ": expected shape (" + std::to_string(rows) + ", " +
        std::to_string(cols) + "), got " + ShapeText(array));
  const float* values = array.data();
  for (int i = 0; i < rows * cols; ++i)
    if (!std::isfinite(values[i]))
      throw std::invalid_argument(what + ": non-finite value " +
                                  std::to_string(values[i]) + " at row " +
                                  std::to_string(i / cols) + ", column " +
                                  std::to_string(i % cols));
}

std::vector<std::string> OverrideList(const py::object& overrides) {
  std::vector<std::string> list;
  if (overrides.is_none()) return list;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& item : overrides.cast<py::dict>())
      list.push_back(py::str(item.first).cast<std::string>() + "=" +
                     py::str(item.second).cast<std::string>());
    return list;
  }
  if (py::isinstance<py::str>(overrides))
    throw std::invalid_argument(
        "overrides: a dict {'key': value} or a list of 'key=value', not a "
        "string");
  for (const auto& item : overrides) list.push_back(py::str(item));
  return list;
}

}  // namespace t2m::python
