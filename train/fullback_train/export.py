"""Weights format v1 (the C++ predictor's file, docs/training.md): a trained net, its input
scaling and its heads, written as text; and a reader that evaluates such a file with numpy,
so the exporter is checked without the C++ side."""
import numpy as np

from . import heads as H
from .model import linear_layers

FORMAT_LINE = "fullback-dnn 1"
_ACT = {"ReLU": "relu", "ELU": "elu", "SELU": "selu", "Tanh": "tanh", "Sigmoid": "sigmoid"}


def _layer_stack(trained):
    """[(activation, W (out x in), b)] in float64, with the first layer widened to every schema
    input (zeros for the columns the net did not use) and the regression targets' scaling
    folded into the last layer, so the file computes raw units."""
    mods = list(trained.net)
    stack = []
    for i, m in enumerate(mods):
        if type(m).__name__ != "Linear":
            continue
        act = "linear"
        if i + 1 < len(mods) and type(mods[i + 1]).__name__ in _ACT:
            act = _ACT[type(mods[i + 1]).__name__]
        stack.append([act, m.weight.detach().double().numpy().copy(), m.bias.detach().double().numpy().copy()])
    used = trained.inputs.used
    w0 = np.zeros((stack[0][1].shape[0], len(used)))
    w0[:, used] = stack[0][1]
    stack[0][1] = w0
    w, b = stack[-1][1], stack[-1][2]
    for h in trained.heads:
        if h.kind == "regression":
            sl = slice(h.offset, h.offset + h.size)
            scale = trained.targets.scale[h.name].astype(np.float64)
            shift = trained.targets.shift[h.name].astype(np.float64)
            w[sl] *= scale[:, None]
            b[sl] = b[sl] * scale + shift
    return stack


def _fmt(values):
    return " ".join(f"{v:.9g}" for v in np.asarray(values, np.float64).ravel())


def write(path, trained, schema_hash, sorting, world, comment=""):
    """Writes `trained` in format v1. `world`: "noisy" (WM inputs) or "fullstate"."""
    if world not in ("noisy", "fullstate"):
        raise ValueError(f"world must be noisy or fullstate, got {world!r}")
    schema_hash = schema_hash or "none"
    if schema_hash != "none" and (len(schema_hash) != 16 or any(c not in "0123456789abcdef" for c in schema_hash)):
        raise ValueError(f"schema hash must be 16 lowercase hex digits or 'none', got {schema_hash!r}")
    stack = _layer_stack(trained)
    n = len(trained.inputs.shift)
    lines = [FORMAT_LINE]
    for c in comment.splitlines():
        lines.append("# " + c)
    lines += [f"schema {schema_hash}", f"sorting {sorting or 'none'}", f"world {world}", f"inputs {n}",
              "normalize " + _fmt(trained.inputs.shift), "  " + _fmt(trained.inputs.scale),
              f"layers {len(stack)}"]
    for act, w, b in stack:
        lines.append(f"layer {act} {w.shape[0]} {w.shape[1]}")
        for row in w:
            lines.append(_fmt(row))
        lines.append(_fmt(b))
    lines.append(f"outputs {len(trained.heads)}")
    for h in trained.heads:
        transform = "softmax" if h.kind == "class" else "identity"
        lines.append(f"output {h.name} {transform} {h.offset} {h.size} {' '.join(h.labels)}")
    lines.append("end")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


class WeightsFile:
    """A format-v1 file read back (strictly: every token where the format puts it)."""

    def __init__(self, path):
        tokens = []
        with open(path) as f:
            for line in f:
                tokens += line.split("#", 1)[0].split()
        self._t, self._i, self.path = tokens, 0, path
        if self._take() != "fullback-dnn" or self._take() != "1":
            raise ValueError(f"{path}: not a fullback-dnn 1 file")
        self.schema = self._key("schema")
        self.sorting = self._key("sorting")
        self.world = self._key("world")
        n = int(self._key("inputs"))
        self._expect("normalize")
        self.shift, self.scale = self._floats(n), self._floats(n)
        self.layers = []
        for _ in range(int(self._key("layers"))):
            self._expect("layer")
            act, out, inp = self._take(), int(self._take()), int(self._take())
            self.layers.append((act, self._floats(out * inp).reshape(out, inp), self._floats(out)))
        self.outputs = []
        for _ in range(int(self._key("outputs"))):
            self._expect("output")
            name, transform, offset, size = self._take(), self._take(), int(self._take()), int(self._take())
            labels = []
            if self._i < len(self._t) and self._t[self._i] not in ("output", "end"):
                labels = [self._take() for _ in range(size)]
            self.outputs.append((name, transform, offset, size, labels))
        self._expect("end")
        if self._i != len(self._t):
            raise ValueError(f"{path}: something after 'end'")

    def _take(self):
        if self._i >= len(self._t):
            raise ValueError(f"{self.path}: file ends early")
        self._i += 1
        return self._t[self._i - 1]

    def _expect(self, word):
        got = self._take()
        if got != word:
            raise ValueError(f"{self.path}: expected '{word}', got '{got}'")

    def _key(self, word):
        self._expect(word)
        return self._take()

    def _floats(self, n):
        return np.array([float(self._take()) for _ in range(n)], np.float64)

    def evaluate(self, x):
        """Per output name, the transformed outputs for schema-normalised inputs x (rows)."""
        a = (np.asarray(x, np.float64) - self.shift) * self.scale
        for act, w, b in self.layers:
            a = a @ w.T + b
            if act == "relu":
                a = np.maximum(a, 0)
            elif act == "tanh":
                a = np.tanh(a)
            elif act == "sigmoid":
                a = 1 / (1 + np.exp(-a))
            elif act == "elu":
                a = np.where(a > 0, a, np.expm1(np.minimum(a, 0)))
            elif act != "linear":
                raise ValueError(f"{self.path}: activation {act} not evaluated here")
        out = {}
        for name, transform, offset, size, _ in self.outputs:
            s = a[:, offset:offset + size]
            if transform == "softmax":
                e = np.exp(s - s.max(1, keepdims=True))
                s = e / e.sum(1, keepdims=True)
            out[name] = s
        return out
