"""Training for Fullback's behaviour predictor: from a collected dataset to the paper's Table 6,
feature importance and weights files the C++ predictor loads (format v1, docs/training.md)."""
