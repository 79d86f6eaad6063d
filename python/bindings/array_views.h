// numpy arrays over the env's own buffers (zero copy) and the checks on
// arrays handed in from Python, shared by the bindings.
#ifndef T2M_PYTHON_BINDINGS_ARRAY_VIEWS_H_
#define T2M_PYTHON_BINDINGS_ARRAY_VIEWS_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

namespace t2m::python {

namespace py = pybind11;

// A read-only [rows × cols] (or [rows] when cols == 0) view of `data` that
// keeps `owner` alive: valid until the owner writes the buffer again.
py::array FloatView(const float* data, int rows, int cols, py::handle owner);
// The same for 0/1 flags, viewed as numpy bool (same byte layout).
py::array FlagView(const uint8_t* data, int rows, py::handle owner);

using FloatArray =
    py::array_t<float, py::array::c_style | py::array::forcecast>;

// Throws std::invalid_argument ("<what>: expected shape (r, c), got (...)")
// unless `array` is [rows × cols], and names the first non-finite entry.
void RequireMatrix(const FloatArray& array, int rows, int cols,
                   const std::string& what);

// Python's "key=value" overrides from a dict (values as str()) or a list.
std::vector<std::string> OverrideList(const py::object& overrides);

}  // namespace t2m::python

#endif  // T2M_PYTHON_BINDINGS_ARRAY_VIEWS_H_
