#include "report/best_marks.h"

#include <algorithm>
#include <cmath>

namespace povbench {

void MarkBest(const std::vector<std::optional<double>>& values, size_t begin,
              size_t end, size_t col, bool larger_is_better,
              TableModel* table) {
  double best = larger_is_better ? -INFINITY : INFINITY;
  double worst = larger_is_better ? INFINITY : -INFINITY;
  int count = 0;
  for (size_t r = begin; r < end; ++r) {
    if (!values[r]) {
      continue;
    }
    ++count;
    best = larger_is_better ? std::max(best, *values[r])
                            : std::min(best, *values[r]);
    worst = larger_is_better ? std::min(worst, *values[r])
                             : std::max(worst, *values[r]);
  }
  if (count < 2 || best == worst) {
    return;
  }
  for (size_t r = begin; r < end; ++r) {
    if (values[r] &&
        std::abs(*values[r] - best) <= 1e-12 * std::max(1.0, std::abs(best))) {
      table->rows[r][col].bold = true;
    }
  }
}

}  // namespace povbench
