#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "world/sensors/camera_model.h"

namespace povbench::povnav {

// Inclusive range of columns.
struct Interval {
  int lo = 0;
  int hi = -1;
};

// The robot's half width in pixels per image row: half of (footprint width
// + 2 margin) as the ground at that row projects, from the calibration;
// rows above the vanishing line use the farthest ground row. Rounded up.
std::vector<int> FootprintHalfWidths(const CameraModel& camera, double width_m,
                                     double margin_m);

// The footprint's clearance per row: `body` is the half width alone, kept
// from the image border (beyond it is unseen, not known to be blocked);
// `obstacle` adds the margin, kept from non-navigable pixels.
struct RowClearance {
  std::vector<int> body;
  std::vector<int> obstacle;
};
RowClearance FootprintClearance(const CameraModel& camera, double width_m,
                                double margin_m);

// Stage 5a: where the robot's centre line may go in I^N, row by row, and
// what of it is reachable from p^s.
//
// Row v of I^N is {u : psi(u) <= v}; its runs of columns, shrunk by the
// row's half width at each end, are the footprint-free columns ("wide
// enough for the footprint at that row"). Runs shrink by the half width
// plus margin where they end at a non-navigable pixel, and by the half
// width alone where they end at the image border: the footprint must stay
// inside what the camera sees, but the unseen is not known to be an
// obstacle, so it gets no margin.
// Reachability grows upwards from the start column at the bottom row: a
// path may shift at most `max_shift` columns per row, so
// reach(v) = free(v) intersected with reach(v + 1) dilated by max_shift.
// The start column is p^s's column, moved to the nearest free column of
// its run when an obstacle beside it is too close.
class FreeSpace {
 public:
  void Compute(const std::vector<int>& psi, int height,
               const RowClearance& clearance, double start_u, int max_shift);

  // True when no path can start: the bottom pixel below p^s is not
  // navigable, or its run is narrower than the footprint.
  bool blocked() const { return blocked_; }
  int start_column() const { return start_column_; }
  int top_row() const { return top_row_; }
  int height() const { return height_; }
  int max_shift() const { return max_shift_; }

  // Row v in [top_row, height - 1].
  const Interval* FreeBegin(int v) const;
  const Interval* FreeEnd(int v) const;
  const Interval* ReachBegin(int v) const;
  const Interval* ReachEnd(int v) const;
  bool WideEnough(int v, int u) const;
  bool Reachable(int v, int u) const;

  // A pixel of the image, (column, row).
  struct Pixel {
    int u = 0;
    int v = 0;
  };
  // The reachable pixel nearest (u, v) in the image (Euclidean distance
  // between pixel centres), or nullopt when nothing is reachable (blocked).
  // Ties go to the higher row (the farther ground), then the left column.
  std::optional<Pixel> NearestReachable(int u, int v) const;

 private:
  // The steps of Compute, each on the row being swept (bottom row up).
  // Fills leaving_ and runs_ with the bottom row's runs of I^N (every
  // column with psi < height).
  void CollectBottomRuns(const std::vector<int>& psi, int height);
  // Removes the `leaving` columns from runs_, splitting the runs that hold
  // them: moves runs_ from row v + 1 to row v.
  void SplitRuns(const std::vector<int>& leaving);
  // Appends runs_ shrunk by `body` at the image border and by `keep` at
  // non-navigable pixels to free_, skipping those left empty.
  void AppendFreeColumns(int body, int keep, int w);
  // Sets start_column_ and blocked_ from the bottom row's free columns
  // free_[free_begin, free_end).
  void ChooseStartColumn(int u0, size_t free_begin, size_t free_end);
  // Appends to reach_ the row below's reach_[below_begin, below_end),
  // dilated by max_shift_, intersected with free_[free_begin, free_end).
  void GrowReach(size_t below_begin, size_t below_end, size_t free_begin,
                 size_t free_end);

  int height_ = 0;
  int top_row_ = 0;
  int max_shift_ = 1;
  bool blocked_ = true;
  int start_column_ = 0;
  // Flat interval lists per row, bottom row first (row v is entry
  // height - 1 - v); each offsets vector has one more entry than rows.
  std::vector<Interval> free_;
  std::vector<size_t> free_offset_;
  std::vector<Interval> reach_;
  std::vector<size_t> reach_offset_;
  // Scratch.
  std::vector<Interval> runs_;
  std::vector<std::vector<int>> leaving_;
};

}  // namespace povbench::povnav
