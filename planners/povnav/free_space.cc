#include "planners/povnav/free_space.h"

#include <algorithm>
#include <cmath>

namespace povbench::povnav {

std::vector<int> FootprintHalfWidths(const CameraModel& camera, double width_m,
                                     double margin_m) {
  std::vector<int> out(camera.height());
  for (int v = 0; v < camera.height(); ++v) {
    const double width =
        camera.GroundWidthPixelsAtRow(v, width_m + 2.0 * margin_m);
    out[v] = static_cast<int>(std::ceil(0.5 * width));
  }
  return out;
}

RowClearance FootprintClearance(const CameraModel& camera, double width_m,
                                double margin_m) {
  return {FootprintHalfWidths(camera, width_m, 0.0),
          FootprintHalfWidths(camera, width_m, margin_m)};
}

namespace {

bool Contains(const Interval* begin, const Interval* end, int u) {
  // Intervals are sorted and disjoint.
  const Interval* it = std::upper_bound(
      begin, end, u, [](int x, const Interval& i) { return x < i.lo; });
  return it != begin && (it - 1)->hi >= u;
}

}  // namespace

void FreeSpace::Compute(const std::vector<int>& psi, int height,
                        const RowClearance& clearance, double start_u,
                        int max_shift) {
  const int w = static_cast<int>(psi.size());
  height_ = height;
  max_shift_ = std::max(max_shift, 1);
  blocked_ = true;
  free_.clear();
  reach_.clear();
  free_offset_.clear();
  reach_offset_.clear();
  top_row_ = height;
  for (int p : psi) {
    top_row_ = std::min(top_row_, p);
  }
  if (top_row_ >= height) {
    return;  // No navigable pixel at all.
  }
  CollectBottomRuns(psi, height);
  const int rows = height - top_row_;
  // Stored bottom-up: row v is entry height - 1 - v.
  free_offset_.assign(rows + 1, 0);
  reach_offset_.assign(rows + 1, 0);
  const int u0 = std::clamp(static_cast<int>(std::floor(start_u)), 0, w - 1);
  for (int v = height - 1; v >= top_row_; --v) {
    const int entry = height - 1 - v;
    if (v < height - 1) {
      SplitRuns(leaving_[v + 1]);
    }
    const size_t free_begin = free_.size();
    AppendFreeColumns(clearance.body[v], clearance.obstacle[v], w);
    const size_t free_end = free_.size();
    free_offset_[entry + 1] = free_end;
    if (v == height - 1) {
      ChooseStartColumn(u0, free_begin, free_end);
      if (!blocked_) {
        reach_.push_back({start_column_, start_column_});
      }
    } else {
      GrowReach(reach_offset_[entry - 1], reach_offset_[entry], free_begin,
                free_end);
    }
    reach_offset_[entry + 1] = reach_.size();
  }
}

void FreeSpace::CollectBottomRuns(const std::vector<int>& psi, int height) {
  const int w = static_cast<int>(psi.size());
  // Columns leave I^N, going up, at the row above their psi.
  leaving_.resize(height + 1);
  for (auto& list : leaving_) {
    list.clear();
  }
  runs_.clear();
  for (int u = 0; u < w; ++u) {
    leaving_[psi[u]].push_back(u);
    if (psi[u] < height) {
      if (!runs_.empty() && runs_.back().hi == u - 1) {
        runs_.back().hi = u;
      } else {
        runs_.push_back({u, u});
      }
    }
  }
}

void FreeSpace::SplitRuns(const std::vector<int>& leaving) {
  for (int u : leaving) {
    // Split the run that holds u.
    auto it =
        std::upper_bound(runs_.begin(), runs_.end(), u,
                         [](int x, const Interval& i) { return x < i.lo; });
    --it;
    const Interval run = *it;
    it = runs_.erase(it);
    if (u + 1 <= run.hi) {
      it = runs_.insert(it, {u + 1, run.hi});
    }
    if (run.lo <= u - 1) {
      runs_.insert(it, {run.lo, u - 1});
    }
  }
}

void FreeSpace::AppendFreeColumns(int body, int keep, int w) {
  for (const Interval& run : runs_) {
    const int lo = run.lo + (run.lo == 0 ? body : keep);
    const int hi = run.hi - (run.hi == w - 1 ? body : keep);
    if (lo <= hi) {
      free_.push_back({lo, hi});
    }
  }
}

void FreeSpace::ChooseStartColumn(int u0, size_t free_begin, size_t free_end) {
  // p^s's column, or the nearest free column of its run.
  for (const Interval& run : runs_) {
    if (run.lo > u0 || u0 > run.hi) {
      continue;
    }
    for (size_t k = free_begin; k < free_end; ++k) {
      const Interval& f = free_[k];
      if (f.lo >= run.lo && f.hi <= run.hi &&
          (blocked_ || std::abs(std::clamp(u0, f.lo, f.hi) - u0) <
                           std::abs(start_column_ - u0))) {
        start_column_ = std::clamp(u0, f.lo, f.hi);
        blocked_ = false;
      }
    }
  }
}

void FreeSpace::GrowReach(size_t below_begin, size_t below_end,
                          size_t free_begin, size_t free_end) {
  // Dilate the row below by max_shift, intersect with this row's free
  // columns, merging touching pieces.
  size_t j = free_begin;
  for (size_t b = below_begin; b < below_end; ++b) {
    const Interval grown{reach_[b].lo - max_shift_, reach_[b].hi + max_shift_};
    while (j < free_end && free_[j].hi < grown.lo) {
      ++j;
    }
    for (size_t k = j; k < free_end && free_[k].lo <= grown.hi; ++k) {
      const Interval cut{std::max(grown.lo, free_[k].lo),
                         std::min(grown.hi, free_[k].hi)};
      if (reach_.size() > below_end && reach_.back().hi >= cut.lo - 1) {
        reach_.back().hi = std::max(reach_.back().hi, cut.hi);
      } else {
        reach_.push_back(cut);
      }
    }
  }
}

const Interval* FreeSpace::FreeBegin(int v) const {
  return free_.data() + free_offset_[height_ - 1 - v];
}
const Interval* FreeSpace::FreeEnd(int v) const {
  return free_.data() + free_offset_[height_ - v];
}
const Interval* FreeSpace::ReachBegin(int v) const {
  return reach_.data() + reach_offset_[height_ - 1 - v];
}
const Interval* FreeSpace::ReachEnd(int v) const {
  return reach_.data() + reach_offset_[height_ - v];
}

bool FreeSpace::WideEnough(int v, int u) const {
  if (v < top_row_ || v >= height_) {
    return false;
  }
  return Contains(FreeBegin(v), FreeEnd(v), u);
}

bool FreeSpace::Reachable(int v, int u) const {
  if (blocked_ || v < top_row_ || v >= height_) {
    return false;
  }
  return Contains(ReachBegin(v), ReachEnd(v), u);
}

std::optional<FreeSpace::Pixel> FreeSpace::NearestReachable(int u,
                                                            int v) const {
  if (blocked_) {
    return std::nullopt;
  }
  // Squared distances are exact integers, so ties are exact too; rows are
  // visited top down and intervals left to right, and only a strictly
  // nearer pixel replaces the best.
  std::optional<Pixel> best;
  long long best_d2 = 0;
  for (int row = top_row_; row < height_; ++row) {
    const long long dv = row - v;
    if (best && dv * dv > best_d2 && row > v) {
      break;  // Every lower row is farther still.
    }
    for (const Interval* it = ReachBegin(row); it != ReachEnd(row); ++it) {
      const int col = std::clamp(u, it->lo, it->hi);
      const long long du = col - u;
      const long long d2 = du * du + dv * dv;
      if (!best || d2 < best_d2) {
        best = Pixel{col, row};
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace povbench::povnav
