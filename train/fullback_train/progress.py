"""Progress lines with an estimate of the time left over a plan of networks."""
import sys
import time


def hms(seconds):
    seconds = int(max(0, seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}h{m:02d}m" if h else f"{m}m{s:02d}s"


class Progress:
    """`total` networks, each of at most `max_epochs` epochs and `max_seconds` (0: none)."""

    def __init__(self, total, max_epochs, max_seconds=0.0, write=None, clock=time.monotonic):
        self.total, self.max_epochs, self.max_seconds = total, max_epochs, max_seconds
        self.write = write or (lambda text: print(text, file=sys.stderr, flush=True))
        self.clock = clock
        self.start = clock()
        self.done_seconds = []          # wall seconds of each finished (or resumed) network
        self.current = 0
        self.net_start = self.start

    def begin(self, index, name):
        self.current, self.name, self.net_start = index, name, self.clock()

    def finish(self, seconds=None):
        self.done_seconds.append(self.clock() - self.net_start if seconds is None else seconds)

    def left(self, epoch=0, net_seconds=0.0):
        """Estimated seconds left: the current net's remaining epochs at its own pace (within
        the budget), then every network not started at the mean pace so far."""
        per_epoch = net_seconds / epoch if epoch else None
        if per_epoch is None and self.done_seconds:
            current = sum(self.done_seconds) / len(self.done_seconds)
        elif per_epoch is None:
            return None
        else:
            current = per_epoch * (self.max_epochs - epoch)
            if self.max_seconds:
                current = min(current, max(0.0, self.max_seconds - net_seconds))
        per_net = (sum(self.done_seconds) / len(self.done_seconds) if self.done_seconds
                   else (per_epoch * self.max_epochs if per_epoch else 0.0))
        if self.max_seconds:
            per_net = min(per_net, self.max_seconds)
        return current + per_net * (self.total - len(self.done_seconds) - 1)

    def epoch(self, epoch, max_epochs, net_seconds, record):
        left = self.left(epoch, net_seconds)
        acc = " ".join(f"{k[4:]}={100 * v:.1f}%" for k, v in record.items()
                       if k.startswith("val_") and k != "val_loss" and k[4:] in ("category", "target_unum"))
        self.line(f"[{self.current + 1}/{self.total} {self.name}] epoch {epoch}/{max_epochs} "
                  f"train_loss={record['train_loss']:.4f} val_loss={record['val_loss']:.4f} {acc} | "
                  f"elapsed {hms(self.clock() - self.start)}, left ~{hms(left) if left is not None else '?'}")

    def line(self, text):
        self.write(text)
