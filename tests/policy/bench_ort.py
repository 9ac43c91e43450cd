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
# Two ways to call it, alternated rep by rep: `sess.run` (what a Python user writes; it converts
# the arguments each call) and IOBinding with inputs and output bound once (onnxruntime's run
# alone, as tract's figure is its run in Rust).
binding = sess.io_binding()
for name, arr in feeds.items():
    binding.bind_cpu_input(name, arr)
for out in sess.get_outputs():
    binding.bind_output(out.name)
calls = {"infer_ms": lambda: sess.run(None, feeds), "infer_bound_ms": lambda: sess.run_with_iobinding(binding)}
times = {k: [] for k in calls}
for i in range(reps + 20):
    for k, call in calls.items():
        t = time.perf_counter()
        call()
        if i >= 20:
            times[k].append((time.perf_counter() - t) * 1e3)


def stats(v):
    v = sorted(v)
    p = lambda q: v[round((len(v) - 1) * q)]
    return {"min": v[0], "p50": p(0.5), "p99": p(0.99), "max": v[-1]}


print(json.dumps({"engine": "onnxruntime", "version": ort.__version__, "threads": 1, "reps": reps,
                  **{k: stats(v) for k, v in times.items()}}))
