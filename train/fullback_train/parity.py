"""Parity of an exported net: the C++ predictor's runtime (fullback-plugin eval-dnn), loading
the run's model.txt, against PyTorch on the run's own trained net (in float64: the value both
float32 implementations approximate), for N input rows of the
dataset in the run's sorting (filled up with column-shuffled rows when the dataset is small).

    python3 -m fullback_train.parity RUN_DIR DATA --plugin-tool build/bin/fullback-plugin
Exit 0 when every class probability agrees within --tol and every regression output within
--reg-tol (relative), and the
file's schema, sorting and world as the C++ tool reads them are the run's."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from .pipeline import load_trained


def exact_outputs(trained, x):
    """The trained net's last layer in float64: the value both float32 implementations (PyTorch's
    and the C++ runtime's) approximate, each with its own summation order."""
    import copy
    import torch
    u = trained.inputs.used
    z = (np.nan_to_num(np.asarray(x, np.float64)[:, u]) - trained.inputs.shift[u]) * trained.inputs.scale[u]
    net = copy.deepcopy(trained.net).double().eval()
    with torch.no_grad():
        return net(torch.from_numpy(z)).numpy()


def torch_outputs(trained, x, exact=True):
    """Every output in the file's order, transformed as the file says (softmax per class head,
    raw units for the regressions); `exact`: from the float64 net, else PyTorch's float32."""
    raw = exact_outputs(trained, x) if exact else trained.outputs(x).astype(np.float64)
    cols = []
    for h in trained.heads:
        s = raw[:, h.offset:h.offset + h.size]
        if h.kind == "class":
            e = np.exp(s - s.max(1, keepdims=True))
            cols.append(e / e.sum(1, keepdims=True))
        else:
            cols.append(trained.targets.raw(h.name, s))
    return np.concatenate(cols, 1)


def parity_rows(features, n, seed=2021):
    """n rows: the data's first rows, then rows whose every column is drawn from the data's
    own column (shuffled independently), so a small dataset still gives n realistic rows."""
    rng = np.random.default_rng(seed)
    take = features[:n]
    if len(take) >= n:
        return take
    extra = np.stack([features[rng.integers(0, len(features), n - len(take)), j]
                      for j in range(features.shape[1])], 1)
    return np.concatenate([take, extra]).astype(np.float32)


def main(argv=None):
    p = argparse.ArgumentParser(prog="fullback_train.parity", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="a run directory of scripts/train.sh (OUT/runs/wm-<sorting>)")
    p.add_argument("data", help="the dataset it was trained on")
    p.add_argument("--plugin-tool", required=True, help="the fullback-plugin binary (eval-dnn, info)")
    p.add_argument("--rows", type=int, default=1000)
    p.add_argument("--tol", type=float, default=1e-5, help="class probabilities: |cpp - torch| <= tol")
    p.add_argument("--reg-tol", type=float, default=2e-5,
                   help="regression outputs (metres, m/cycle, cos/sin): |cpp - exact| <= reg-tol * max(1, |exact|); "
                        "the shipped net's float32 target x is 1.1e-5 from the float64 value")
    p.add_argument("--float32-reference", action="store_true",
                   help="compare with PyTorch's float32 outputs instead of the float64 net")
    args = p.parse_args(argv)
    from .source import DatasetSource

    with open(os.path.join(args.run, "result.json")) as f:
        result = json.load(f)
    model = os.path.join(args.run, "model.txt")
    trained = load_trained(os.path.join(args.run, "trained.pt"))
    data = DatasetSource(args.data).load(result["sorting"], result["world"])
    x = parity_rows(data.features, args.rows)
    expected = torch_outputs(trained, x, exact=not args.float32_reference)

    info = subprocess.run([args.plugin_tool, "info", model], capture_output=True, text=True)
    if info.returncode != 0:
        print(f"parity: {args.plugin_tool} info {model} failed: {info.stderr.strip()}", file=sys.stderr)
        return 1
    words = info.stdout.split()
    for want in (result["sorting"], result["world"], data.schema_hash):
        if want not in words:
            print(f"parity: the C++ tool does not read '{want}' from {model}:\n{info.stdout}", file=sys.stderr)
            return 1

    with tempfile.TemporaryDirectory() as tmp:
        inputs = os.path.join(tmp, "inputs.txt")
        np.savetxt(inputs, x.astype(np.float32), fmt="%.9g")
        run = subprocess.run([args.plugin_tool, "eval-dnn", model, inputs], capture_output=True, text=True)
    if run.returncode != 0:
        print(f"parity: eval-dnn failed ({run.returncode}): {run.stderr.strip()}", file=sys.stderr)
        return 1
    got = np.array([[float(v) for v in line.split()] for line in run.stdout.splitlines() if line.strip()])
    if got.shape != expected.shape:
        print(f"parity: eval-dnn printed {got.shape}, PyTorch has {expected.shape}", file=sys.stderr)
        return 1
    err = np.abs(got - expected) / np.maximum(1.0, np.abs(expected))
    limit = np.zeros(expected.shape[1])
    is_class = np.zeros(expected.shape[1], bool)
    for h in trained.heads:
        limit[h.offset:h.offset + h.size] = args.tol if h.kind == "class" else args.reg_tol
        is_class[h.offset:h.offset + h.size] = h.kind == "class"
    worst_of = lambda cols: f"{err[:, cols].max():.3g}" if cols.any() else "n/a"
    worst = np.unravel_index(np.argmax(err), err.shape)
    same_class = all((got[:, h.offset:h.offset + h.size].argmax(1) == expected[:, h.offset:h.offset + h.size].argmax(1)).all()
                     for h in trained.heads if h.kind == "class")
    print(f"parity: {len(x)} rows x {expected.shape[1]} outputs, sorting {result['sorting']}, world {result['world']}: "
          f"max error {err.max():.3g} (row {worst[0]}, output {worst[1]}); class outputs {worst_of(is_class)} "
          f"(tolerance {args.tol:g}), regression outputs {worst_of(~is_class)} (tolerance {args.reg_tol:g}); "
          f"same predicted classes: {same_class}")
    return 0 if (err <= limit).all() else 1


if __name__ == "__main__":
    sys.exit(main())
