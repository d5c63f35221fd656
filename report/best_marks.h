#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "report/table_model.h"

namespace povbench {

// Marks bold, within rows [begin, end) of `table`, the cells of column
// `col` whose value (values[r], none: not compared) is the best of the
// group, larger or smaller; ties all marked; none when fewer than two
// rows have a value or all are equal, as then nothing stands out.
void MarkBest(const std::vector<std::optional<double>>& values, size_t begin,
              size_t end, size_t col, bool larger_is_better, TableModel* table);

}  // namespace povbench
