"""Run onnxruntime (1 thread) on the tensors `dump_observation` wrote and compare its output
with tract's. Usage: python ort_check.py MODEL.onnx DUMP.json  -> prints max abs difference;
exit 1 when it exceeds 1e-4 (relative to the output scale)."""
import json
import sys

import numpy as np
import onnxruntime as ort

model, dump = sys.argv[1], sys.argv[2]
with open(dump) as f:
    d = json.load(f)
opts = ort.SessionOptions()
opts.intra_op_num_threads = 1
opts.inter_op_num_threads = 1
sess = ort.InferenceSession(model, opts, providers=["CPUExecutionProvider"])
feeds = {i["name"]: np.asarray(i["data"], dtype=np.float32).reshape(i["shape"]) for i in d["inputs"]}
out = sess.run(None, feeds)[0].reshape(-1)
tract = np.asarray(d["output"], dtype=np.float32)
diff = float(np.max(np.abs(out - tract)))
scale = max(1.0, float(np.max(np.abs(out))))
print(f"max_abs_diff {diff:.3e} scale {scale:.3e}")
sys.exit(0 if diff <= 1e-4 * scale else 1)
