"""DatasetSource: a collected dataset read through its own reader, fullback_data (schema.json,
rows, masks, labels, sortings), turned into TrainingData for one sorting and world."""


class DatasetSource:
    def __init__(self, path, max_matches=0):
        try:
            import fullback_data  # noqa: F401  (train/fullback_data, beside this package)
        except ImportError as e:
            raise ValueError(f"cannot read {path}: the dataset reader fullback_data is missing ({e})")
        raise ValueError(f"cannot read {path}: the dataset reader's interface is not wired in yet")
