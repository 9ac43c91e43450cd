"""onnxruntime latency (1 thread) on a model with the tensors `dump_observation` wrote.
Usage: python bench_ort.py MODEL.onnx DUMP.json REPS -> one JSON line (milliseconds)."""
import json
import sys
import time

import numpy as np
import onnxruntime as ort

model, dump, reps = sys.argv[1], sys.argv[2], int(sys.argv[3])
with open(dump) as f:
    d = json.load(f)
opts = ort.SessionOptions()
opts.intra_op_num_threads = 1
opts.inter_op_num_threads = 1
opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
sess = ort.InferenceSession(model, opts, providers=["CPUExecutionProvider"])
feeds = {i["name"]: np.asarray(i["data"], dtype=np.float32).reshape(i["shape"]) for i in d["inputs"]}
times = []
for i in range(reps + 20):
    t = time.perf_counter()
    sess.run(None, feeds)
    if i >= 20:
        times.append((time.perf_counter() - t) * 1e3)
times.sort()
p = lambda q: times[round((len(times) - 1) * q)]
print(json.dumps({"engine": "onnxruntime", "version": ort.__version__, "threads": 1, "reps": reps,
                  "infer_ms": {"min": times[0], "p50": p(0.5), "p99": p(0.99), "max": times[-1]}}))
