#include "world/sensors/navigability_mask.h"

#include <algorithm>

namespace povbench {

namespace {

// mask[i] = 255 where labels[i] is one of the first N ids, else 0, then
// flipped by `flip`: one pass that the compiler vectorises, with N
// compares a byte (N known here, so that one id costs one compare).
template <int N>
void MaskOfIds(const uint8_t* labels, size_t n,
               const std::array<uint8_t, 4>& ids, uint8_t flip, uint8_t* mask) {
  const uint8_t a = ids[0], b = ids[1], c = ids[2], d = ids[3];
  for (size_t i = 0; i < n; ++i) {
    const uint8_t l = labels[i];
    bool hit = l == a;
    if constexpr (N > 1) {
      hit |= l == b;
    }
    if constexpr (N > 2) {
      hit |= l == c;
    }
    if constexpr (N > 3) {
      hit |= l == d;
    }
    mask[i] = static_cast<uint8_t>(-static_cast<uint8_t>(hit)) ^ flip;
  }
}

void MaskOfFewIds(const uint8_t* labels, size_t n,
                  const std::array<uint8_t, 4>& ids, int count, uint8_t flip,
                  uint8_t* mask) {
  switch (count) {
    case 1:
      return MaskOfIds<1>(labels, n, ids, flip, mask);
    case 2:
      return MaskOfIds<2>(labels, n, ids, flip, mask);
    case 3:
      return MaskOfIds<3>(labels, n, ids, flip, mask);
    default:
      return MaskOfIds<4>(labels, n, ids, flip, mask);
  }
}

}  // namespace

NavigabilityMasker::NavigabilityMasker(const NavigableTable& table)
    : table_(table) {
  std::array<uint8_t, 256> navigable, blocked;
  int navigable_count = 0, blocked_count = 0;
  for (int i = 0; i < 256; ++i) {
    if (table[i]) {
      navigable[navigable_count++] = static_cast<uint8_t>(i);
    } else {
      blocked[blocked_count++] = static_cast<uint8_t>(i);
    }
  }
  minority_blocked_ = blocked_count < navigable_count;
  const uint8_t* ids = minority_blocked_ ? blocked.data() : navigable.data();
  minority_count_ = minority_blocked_ ? blocked_count : navigable_count;
  for (int k = 0; k < 4 && minority_count_ > 0; ++k) {
    minority_[k] = ids[std::min(k, minority_count_ - 1)];
  }
}

void NavigabilityMasker::Apply(const cv::Mat& labels, cv::Mat* mask) const {
  CV_Assert(labels.type() == CV_8U);
  // cv::LUT on bytes is a scalar loop in Debian's OpenCV, and a compare
  // per class a pass over the image each (with OpenCV's per-call trace
  // overhead): together a tenth of a paper run.
  mask->create(labels.size(), CV_8U);
  if (minority_count_ > 4) {
    for (int v = 0; v < labels.rows; ++v) {
      const uint8_t* in = labels.ptr<uint8_t>(v);
      uint8_t* out = mask->ptr<uint8_t>(v);
      for (int u = 0; u < labels.cols; ++u) {
        out[u] = table_[in[u]] ? 255 : 0;
      }
    }
    return;
  }
  const uint8_t flip_bits = minority_blocked_ ? 255 : 0;
  if (minority_count_ == 0) {
    mask->setTo(flip_bits);
    return;
  }
  if (labels.isContinuous() && mask->isContinuous()) {
    MaskOfFewIds(labels.data, labels.total(), minority_, minority_count_,
                 flip_bits, mask->data);
    return;
  }
  for (int v = 0; v < labels.rows; ++v) {
    MaskOfFewIds(labels.ptr<uint8_t>(v), labels.cols, minority_,
                 minority_count_, flip_bits, mask->ptr<uint8_t>(v));
  }
}

void NavigabilityMask(const cv::Mat& labels, const NavigableTable& table,
                      cv::Mat* mask) {
  NavigabilityMasker(table).Apply(labels, mask);
}

cv::Mat NavigabilityMask(const cv::Mat& labels, const NavigableTable& table) {
  cv::Mat mask;
  NavigabilityMask(labels, table, &mask);
  return mask;
}

}  // namespace povbench
