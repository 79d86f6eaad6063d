// `policy export --out X.onnx`: the TorchScript export, converted to ONNX by
// python/onnx_export.py (python3-torch's exporter; libtorch has none) and
// checked against TorchScript where python3-opencv is installed.
#ifndef T2M_APPS_ONNX_EXPORT_H_
#define T2M_APPS_ONNX_EXPORT_H_

#include <string>

namespace t2m::apps {

// True if `path` names an ONNX file (".onnx").
bool IsOnnxPath(const std::string& path);

// Writes `out` (atomically) from the policy file `policy`; throws
// std::runtime_error in one line when Python or its torch is missing or the
// conversion fails (its own last line).
void ExportOnnx(const std::string& policy, const std::string& out);

}  // namespace t2m::apps

#endif  // T2M_APPS_ONNX_EXPORT_H_
