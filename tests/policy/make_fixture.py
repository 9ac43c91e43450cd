"""Write the random-weight PointNet-style fixture `tests/policy/fixtures/pointnet/policy.onnx`.

PyTorch is too large to install on CI (the PyPI wheel pulls several GB of CUDA libraries), so
this builds, with the `onnx` helper API, the graph `torch.onnx.export` (opset 17, dynamo=False)
emits for the module below, including its conventions: `/module/Op` node names, parameters as
initializers named by their state-dict keys, `onnx::` intermediate names, a symbolic
`batch_size` first dim on every input and output, producer `pytorch`.

    class PointNetPolicy(nn.Module):            # points (B, 4096, 6), state (B, 24), indicator (B, 3)
        def __init__(self):
            self.backbone = nn.Sequential(nn.Conv1d(6, 64, 1), nn.ReLU(), nn.Conv1d(64, 128, 1),
                                          nn.ReLU(), nn.Conv1d(128, 256, 1))
            self.head = nn.Sequential(nn.Linear(283, 256), nn.ReLU(), nn.Linear(256, 128),
                                      nn.ReLU(), nn.Linear(128, 10))
        def forward(self, points, state, indicator):
            f = self.backbone(points.transpose(1, 2)).max(dim=2)[0]
            return self.head(torch.cat([f, state, indicator], dim=1))   # action (B, 10)

Usage: python make_fixture.py OUT.onnx [SEED]
"""
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

N_POINTS, STATE_DIM, OUT_DIM = 4096, 24, 10
CONV = [6, 64, 128, 256]
HEAD = [CONV[-1] + STATE_DIM + 3, 256, 128, OUT_DIM]


def build(seed: int) -> onnx.ModelProto:
    rng = np.random.default_rng(seed)
    inits, nodes = [], []

    def param(name, shape, fan_in):
        # PyTorch's default init range: U(-1/sqrt(fan_in), 1/sqrt(fan_in)).
        bound = 1.0 / np.sqrt(fan_in)
        inits.append(numpy_helper.from_array(
            rng.uniform(-bound, bound, size=shape).astype(np.float32), name))
        return name

    nodes.append(helper.make_node("Transpose", ["points"], ["/Transpose_output_0"],
                                  name="/Transpose", perm=[0, 2, 1]))
    x = "/Transpose_output_0"
    for i in range(len(CONV) - 1):
        idx = 2 * i
        w = param(f"backbone.{idx}.weight", (CONV[i + 1], CONV[i], 1), CONV[i])
        b = param(f"backbone.{idx}.bias", (CONV[i + 1],), CONV[i])
        out = f"/backbone/backbone.{idx}/Conv_output_0"
        nodes.append(helper.make_node("Conv", [x, w, b], [out], name=f"/backbone/backbone.{idx}/Conv",
                                      dilations=[1], group=1, kernel_shape=[1], pads=[0, 0],
                                      strides=[1]))
        x = out
        if i < len(CONV) - 2:
            out = f"/backbone/backbone.{idx + 1}/Relu_output_0"
            nodes.append(helper.make_node("Relu", [x], [out], name=f"/backbone/backbone.{idx + 1}/Relu"))
            x = out
    nodes.append(helper.make_node("ReduceMax", [x], ["/ReduceMax_output_0"], name="/ReduceMax",
                                  axes=[2], keepdims=0))
    nodes.append(helper.make_node("Concat", ["/ReduceMax_output_0", "state", "indicator"],
                                  ["/Concat_output_0"], name="/Concat", axis=1))
    x = "/Concat_output_0"
    for i in range(len(HEAD) - 1):
        idx = 2 * i
        w = param(f"head.{idx}.weight", (HEAD[i + 1], HEAD[i]), HEAD[i])
        b = param(f"head.{idx}.bias", (HEAD[i + 1],), HEAD[i])
        last = i == len(HEAD) - 2
        out = "action" if last else f"/head/head.{idx}/Gemm_output_0"
        nodes.append(helper.make_node("Gemm", [x, w, b], [out], name=f"/head/head.{idx}/Gemm",
                                      alpha=1.0, beta=1.0, transB=1))
        x = out
        if not last:
            out = f"/head/head.{idx + 1}/Relu_output_0"
            nodes.append(helper.make_node("Relu", [x], [out], name=f"/head/head.{idx + 1}/Relu"))
            x = out

    def io(name, *dims):
        return helper.make_tensor_value_info(name, TensorProto.FLOAT, ["batch_size", *dims])

    graph = helper.make_graph(nodes, "main_graph",
                              [io("points", N_POINTS, 6), io("state", STATE_DIM), io("indicator", 3)],
                              [io("action", OUT_DIM)], initializer=inits)
    model = helper.make_model(graph, producer_name="pytorch", producer_version="2.5.1",
                              opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model, full_check=True)
    return model


if __name__ == "__main__":
    out = sys.argv[1]
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    onnx.save(build(seed), out)
    print(f"wrote {out}")
