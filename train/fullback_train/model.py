"""One multi-head MLP per sorting, trained with Adam on float32 in large batches, early
stopping on the validation loss, a time budget, and a checkpoint after every epoch so an
interrupted run continues where it stopped."""
import math
import os
import time
from dataclasses import dataclass, asdict, field

import numpy as np
import torch
from torch import nn

from . import heads as H

ACTIVATIONS = {"relu": nn.ReLU, "elu": nn.ELU, "tanh": nn.Tanh, "selu": nn.SELU, "sigmoid": nn.Sigmoid}


@dataclass
class TrainConfig:
    hidden: tuple = (64, 64)
    activation: str = "relu"
    batch: int = 1024
    lr: float = 2e-3
    weight_decay: float = 1e-5
    max_epochs: int = 30
    patience: int = 3              # epochs without a better validation loss before stopping
    max_seconds: float = 0.0       # time budget per network (0: none)
    max_train_rows: int = 0        # train on at most this many rows (0: all)
    val_rows: int = 20000          # validation rows scored after each epoch
    seed: int = 2021
    threads: int = 0               # torch threads (0: torch's default)

    def to_dict(self):
        d = asdict(self)
        d["hidden"] = list(self.hidden)
        return d

    def identity(self):
        """What defines the net a run makes: everything but the time budget and the threads
        (a resumed or reused run may have had another budget)."""
        d = self.to_dict()
        del d["max_seconds"], d["threads"]
        return d


class InputScaler:
    """x' = (x - shift) * scale on the schema-normalised features, from the training rows.
    A column that never varies in training gets scale 0: the net learns nothing from it and
    it is dropped from the first layer while training (the exporter writes zero weights)."""

    def __init__(self, x):
        x = np.nan_to_num(np.asarray(x, np.float32))
        if len(x):
            shift = x.mean(0, dtype=np.float64)
            std = x.std(0, dtype=np.float64)
        else:
            shift = std = np.zeros(x.shape[1])
        self.used = std > 1e-7
        self.scale = np.where(self.used, 1.0 / np.where(self.used, std, 1.0), 0.0)
        self.shift = np.where(self.used, shift, 0.0)

    def transform(self, x):
        """Only the used columns, scaled, float32 (what the trainable net sees)."""
        u = self.used
        out = (np.nan_to_num(x[:, u]) - self.shift[u].astype(np.float32)) * self.scale[u].astype(np.float32)
        return out.astype(np.float32, copy=False)

    def to_dict(self):
        return {"shift": self.shift.tolist(), "scale": self.scale.tolist()}

    @classmethod
    def from_dict(cls, d):
        s = cls.__new__(cls)
        s.shift = np.asarray(d["shift"], np.float64)
        s.scale = np.asarray(d["scale"], np.float64)
        s.used = s.scale != 0
        return s


def make_mlp(n_in, hidden, n_out, activation="relu"):
    layers, prev = [], n_in
    for width in hidden:
        layers += [nn.Linear(prev, width), ACTIVATIONS[activation]()]
        prev = width
    layers.append(nn.Linear(prev, n_out))
    return nn.Sequential(*layers)


def linear_layers(net):
    return [m for m in net if isinstance(m, nn.Linear)]


@dataclass
class Trained:
    net: nn.Module
    heads: list
    inputs: InputScaler
    targets: H.TargetScaler
    config: TrainConfig
    history: list = field(default_factory=list)   # one dict per epoch
    seconds: float = 0.0
    stopped: str = ""

    def outputs(self, features, batch=8192):
        """Raw last-layer outputs for schema-normalised features (numpy in, numpy out)."""
        x = self.inputs.transform(features)
        self.net.eval()
        out = []
        with torch.no_grad():
            for i in range(0, len(x), batch):
                out.append(self.net(torch.from_numpy(x[i:i + batch])).numpy())
        return np.concatenate(out) if out else np.zeros((0, H.width(self.heads)), np.float32)

    def predict(self, features):
        return H.decode(self.heads, self.outputs(features), self.targets)


def _tensors(x, targets, scaler, heads):
    t = {}
    for h in heads:
        y, m = targets[h.name]
        if h.kind == "regression":
            y = scaler.standardise(h.name, y).astype(np.float32)
        t[h.name] = (torch.from_numpy(np.ascontiguousarray(y)), torch.from_numpy(m))
    return torch.from_numpy(x), t


def _batch(t, idx):
    return {k: (y[idx], m[idx]) for k, (y, m) in t.items()}


def _evaluate_loss(net, heads, x, t, batch=8192):
    net.eval()
    total, n = 0.0, 0
    with torch.no_grad():
        for i in range(0, len(x), batch):
            sl = slice(i, i + batch)
            l, _ = H.loss(heads, net(x[sl]), {k: (y[sl], m[sl]) for k, (y, m) in t.items()})
            total += float(l) * len(x[sl])
            n += len(x[sl])
    return total / max(n, 1)


def _val_accuracy(net, heads, x, t):
    net.eval()
    with torch.no_grad():
        out = net(x)
    acc = {}
    for h in heads:
        if h.kind != "class":
            continue
        y, m = t[h.name]
        if bool(m.any()):
            acc[h.name] = float((out[:, h.offset:h.offset + h.size].argmax(1)[m] == y[m]).float().mean())
    return acc


def fit(train, val, heads, config, checkpoint=None, progress=None):
    """Trains a multi-head net on `train`, early-stopped on `val` (TrainingData both).
    `checkpoint`: a file written after every epoch and read back first (resume).
    `progress(epoch, max_epochs, seconds_so_far, record)`: called after each epoch."""
    if config.threads:
        torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed)
    rng = np.random.default_rng(config.seed)
    if config.max_train_rows and len(train) > config.max_train_rows:
        train = train.subset(np.sort(rng.choice(len(train), config.max_train_rows, replace=False)))
    if config.val_rows and len(val) > config.val_rows:
        val = val.subset(np.sort(rng.choice(len(val), config.val_rows, replace=False)))

    inputs = InputScaler(train.features)
    train_targets = H.head_targets(train, heads)
    targets = H.TargetScaler(heads, train_targets)
    xt, tt = _tensors(inputs.transform(train.features), train_targets, targets, heads)
    xv, tv = _tensors(inputs.transform(val.features), H.head_targets(val, heads), targets, heads)

    net = make_mlp(xt.shape[1], config.hidden, H.width(heads), config.activation)
    opt = torch.optim.Adam(net.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    history, best, best_state, epoch, seconds, stale = [], math.inf, None, 0, 0.0, 0
    if checkpoint and os.path.exists(checkpoint):
        state = torch.load(checkpoint)
        if state.get("config") == config.identity() and state.get("n_in") == xt.shape[1]:
            net.load_state_dict(state["net"])
            opt.load_state_dict(state["opt"])
            history, best, best_state = state["history"], state["best"], state["best_state"]
            epoch, seconds, stale = state["epoch"], state["seconds"], state["stale"]
            torch.set_rng_state(state["torch_rng"])
    stopped = "max_epochs"
    while epoch < config.max_epochs:
        if stale >= config.patience:
            stopped = "early_stopping"
            break
        if config.max_seconds and seconds >= config.max_seconds:
            stopped = "time_budget"
            break
        start = time.monotonic()
        net.train()
        perm = torch.randperm(len(xt))
        run, n = 0.0, 0
        for i in range(0, len(xt), config.batch):
            if config.max_seconds and seconds + time.monotonic() - start >= config.max_seconds and n:
                break                       # the budget ends inside an epoch: score what we have
            idx = perm[i:i + config.batch]
            opt.zero_grad()
            l, _ = H.loss(heads, net(xt[idx]), _batch(tt, idx))
            l.backward()
            opt.step()
            run += float(l) * len(idx)
            n += len(idx)
        val_loss = _evaluate_loss(net, heads, xv, tv)
        record = {"epoch": epoch + 1, "train_loss": run / max(n, 1), "val_loss": val_loss,
                  **{f"val_{k}": v for k, v in _val_accuracy(net, heads, xv, tv).items()}}
        history.append(record)
        if val_loss < best - 1e-4:
            best, stale = val_loss, 0
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        else:
            stale += 1
        epoch += 1
        seconds += time.monotonic() - start
        if checkpoint:
            tmp = checkpoint + ".tmp"
            torch.save({"config": config.identity(), "n_in": xt.shape[1], "net": net.state_dict(),
                        "opt": opt.state_dict(), "history": history, "best": best,
                        "best_state": best_state, "epoch": epoch, "seconds": seconds,
                        "stale": stale, "torch_rng": torch.get_rng_state()}, tmp)
            os.replace(tmp, checkpoint)
        if progress:
            progress(epoch, config.max_epochs, seconds, record)
    if stale >= config.patience and stopped == "max_epochs" and epoch < config.max_epochs:
        stopped = "early_stopping"
    if best_state is not None:
        net.load_state_dict(best_state)
    net.eval()
    return Trained(net, heads, inputs, targets, config, history, seconds, stopped)
