"""python3 -m fullback_data DIR: rows, files, torn rows dropped, label distributions and the
missing rate of every mask (player masks among present players), read through this package."""
import sys

import numpy as np

from .reader import open_dataset
from .schema import SchemaError


def main(argv):
    if len(argv) != 1:
        print("usage: python3 -m fullback_data DIR", file=sys.stderr)
        return 2
    try:
        ds = open_dataset(argv[0])
    except (SchemaError, OSError) as e:
        print(f"fullback_data: {e}", file=sys.stderr)
        return 1
    print(ds.summary())
    if ds.rows == 0:
        return 0
    labels = ds.labels()
    for name in [n for n in ("category", "description") if n in labels]:
        names = ds.schema.label_names(name)
        codes, counts = np.unique(labels[name], return_counts=True)
        print(f"{name}: " + ", ".join(f"{names[c] if 0 <= c < len(names) else c} {n / ds.rows:.1%}"
                                      for c, n in zip(codes, counts)))
    f = ds.features()
    rates = {}
    for i, c in enumerate(ds.schema.columns[ds.schema.feature_begin:ds.schema.feature_begin + ds.schema.feature_count]):
        if c.get("kind") != "mask":
            continue
        v = f[:, i]
        if c.get("team") is not None and c["feature"] != "m_present":
            team = c["team"]
            present = f[:, ds.schema.slot_feature(team, c["slot"], "m_present")] > 0.5
            v = v[present]
        key = ("tm." if c.get("team") == "ours" else "op." if c.get("team") == "theirs" else "") + c["feature"]
        missing, total = rates.get(key, (0, 0))
        rates[key] = (missing + int((v < 0.5).sum()), total + len(v))
    for key in sorted(rates):
        m, t = rates[key]
        print(f"  {key:16s} {m / max(t, 1):6.1%} missing")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
