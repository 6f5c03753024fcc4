#pragma once
// What `fullback-dataset info` and `export-csv` print, over a DatasetDir.
#include <cstdint>
#include <ostream>

#include <fullback/dataset/dataset_reader.h>

namespace fullback::dataset {

/// Rows, files, matches, columns, label distributions, missing rates, dropped torn rows.
void print_info(const DatasetDir& d, std::ostream& out);
/// The schema's columns (and the file's opponent) as CSV; NaN as "nan". Returns rows written.
std::int64_t export_csv(const DatasetDir& d, std::ostream& out, std::int64_t max_rows);

}  // namespace fullback::dataset
