#!/usr/bin/env python3
"""A policy's TorchScript module (`tac2motion policy export`) as ONNX, for a
robot computer without libtorch (ONNX Runtime, OpenCV's DNN, TensorRT).

    /usr/bin/python3 python/onnx_export.py policy.ts policy.onnx

`tac2motion policy export FILE --out X.onnx` runs this. The graph is the
TorchScript module's: observation normalizer, clip, actor mean, tanh-free
clip to [-1, 1], rebuilt in float32 without the module's shape assert;
input "obs" [batch, obs_dim] float32, output "actions" [batch, action_dim].
Opset 10: OpenCV 4.6's DNN (Debian bookworm) reads Clip only before 11. The file is written atomically, then checked: where
OpenCV's DNN module is installed (python3-opencv) the ONNX graph runs on
random observations and must agree with the TorchScript module.
"""

import os
import sys
import warnings


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: onnx_export.py POLICY.ts OUT.onnx")
    source, out = argv[1], argv[2]
    import torch  # python3-torch (Debian)

    module = torch.jit.load(source)
    obs_dim = int(module.obs_dim)
    graph = Float32Actor(module)
    tmp = f"{out}.tmp.{os.getpid()}"
    try:
        with warnings.catch_warnings():  # "no signature found" for a ScriptMethod
            warnings.simplefilter("ignore")
            torch.onnx.export(graph, (torch.zeros(1, obs_dim),), tmp,
                              input_names=["obs"], output_names=["actions"],
                              dynamic_axes={"obs": {0: "batch"}, "actions": {0: "batch"}},
                              opset_version=10)
        check = verify(module, tmp, obs_dim)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(f"wrote {out}: ONNX (opset 10), obs[batch, {obs_dim}] -> actions; {check}")


def Float32Actor(module):
    """The TorchScript module's computation as a plain float32 module: its
    assert and float64 normalizer become ops ONNX runtimes all support."""
    import torch

    weights = dict(module.named_parameters())
    layers = sum(1 for name in weights if name.startswith("w"))
    code = module.code
    activations = {"torch.elu(": torch.nn.functional.elu, "torch.relu(": torch.relu,
                   "torch.tanh(": torch.tanh}
    found = [f for key, f in activations.items() if key in code]
    if layers < 1 or len(found) != 1:
        raise SystemExit("onnx_export: not a tac2motion policy module (expected w0.. and "
                         "one of elu/relu/tanh)")

    class Actor(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.register_buffer("mean", module.obs_mean.detach().float())
            self.register_buffer("inv_std", module.obs_inv_std.detach().float())
            self.clip = float(module.obs_clip)
            self.w = torch.nn.ParameterList(
                [torch.nn.Parameter(weights[f"w{i}"].detach()) for i in range(layers)])
            self.b = torch.nn.ParameterList(
                [torch.nn.Parameter(weights[f"b{i}"].detach()) for i in range(layers)])

        def forward(self, obs):
            x = torch.clamp((obs - self.mean) * self.inv_std, -self.clip, self.clip)
            for i in range(layers):
                x = x @ self.w[i].t() + self.b[i]
                if i + 1 < layers:
                    x = found[0](x)
            return torch.clamp(x, -1.0, 1.0)

    return Actor().eval()


def verify(module, path, obs_dim):
    try:
        import cv2  # python3-opencv
    except ImportError:
        return "not run (install python3-opencv to check it against TorchScript)"
    import numpy as np
    import torch

    rng = np.random.default_rng(0)
    obs = rng.normal(0, 1, (16, obs_dim)).astype(np.float32)
    net = cv2.dnn.readNetFromONNX(path)
    net.setInput(obs, "obs")
    got = net.forward()
    want = module(torch.from_numpy(obs)).detach().numpy()
    err = float(np.max(np.abs(got - want)))
    if not err < 1e-4:
        raise SystemExit(f"onnx_export: the ONNX graph disagrees with TorchScript by {err:g}")
    return f"agrees with TorchScript under OpenCV {cv2.__version__} DNN to {err:.1e}"


if __name__ == "__main__":
    main(sys.argv)
