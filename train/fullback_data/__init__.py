"""fullback_data: reads a Fullback kick-decision dataset (docs/dataset.md) with numpy only.

    import fullback_data as fd
    ds = fd.open_dataset("/data/ds1")          # checks schema.json, lists the row files
    print(ds.rows, ds.dropped_torn_rows)
    X = ds.features(sorting="unum_fk")         # (N, 951) float32 raw, sorted per team
    Xn = ds.schema.normalise(X)                # the schema's normalisation, missing -> 0
    y = ds.labels()                            # category, target_unum, description, ... (+ target_index per sorting)

Everything about the layout comes from the dataset's schema.json; this package never lists
columns. Sorting gives exactly the C++ order (fullback::features::sort_team).
"""
from .schema import Schema, SchemaError, load_schema
from .reader import Dataset, DatasetFile, open_dataset, read_npy_rows
from .sorting import SORTINGS, apply_sorting, sort_order, target_index

__all__ = [
    "Schema", "SchemaError", "load_schema", "Dataset", "DatasetFile", "open_dataset", "read_npy_rows",
    "SORTINGS", "apply_sorting", "sort_order", "target_index",
]
