#pragma once
// `cecbs batch --merge OUT IN...`: the CSVs of a batch's shards (batch.hpp),
// run on many machines, joined into one CSV that `batch --summary` and a
// resumed batch read as if one machine had run them all.

#include <cstddef>
#include <string>
#include <vector>

namespace cecbs::tools {

// Writes to `out` the header of the inputs and each of their rows once, in the
// batch's order of runs: by scenario (as the batch sorts them), configuration
// (by name: a CSV does not say in which order the batch gave them) and seed (by
// value). A row given twice with the same fields is written once. Returns the
// number of rows written. `out` is written atomically (a temporary file renamed
// over it), so a failed merge leaves it as it was.
// Throws std::invalid_argument, naming the file (and line), when an input
// cannot be read or is empty; when its header differs from the first input's
// or lacks the column scenario or seed (config is `default` where absent); when
// a row has another number of fields than the header or a seed that is not a
// whole number; when its last line has no newline (a batch killed while
// writing it: resume that batch first); when two rows of one (scenario, config,
// seed) differ, naming the run and both files and lines; when `out` is one of
// the inputs or cannot be written.
std::size_t merge_batch_csvs(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace cecbs::tools
