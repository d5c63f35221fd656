#include "world/sensors/segmentation.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "world/sensors/segmentation_sampling.h"

namespace povbench {
namespace {

using segmentation_sampling::Gap;
using segmentation_sampling::GapScale;
using segmentation_sampling::Poisson;
using segmentation_sampling::RunEnd;

constexpr int kMaxJitter = 1 << 20;
// Rates that add up to 1 in decimal may exceed it by rounding.
constexpr double kRateSlack = 1e-9;
// Marks a column whose current row is not uniform along its row window.
constexpr int kNoRun = std::numeric_limits<int>::max();

bool IsProbability(double p) {
  return p >= 0.0 && p <= 1.0;
}
bool IsCount(double x) {
  return x >= 0.0 && std::isfinite(x);
}

void Validate(const SegmentationSpec& spec) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("segmentation: " + what);
  };
  if (spec.model != "perfect" && spec.model != "noisy") {
    fail("unknown model \"" + spec.model + "\"");
  }
  if (!IsProbability(spec.flip) || !IsProbability(spec.flicker)) {
    fail("flip and flicker must be in [0, 1]");
  }
  if (spec.jitter < 0) {
    fail("jitter must be >= 0");
  }
  if (!IsCount(spec.false_blobs) || !IsCount(spec.missed_blobs) ||
      !IsCount(spec.strength)) {
    fail("blob counts and strength must be finite and >= 0");
  }
  if (!(spec.blob_radius_min >= 0.0 &&
        spec.blob_radius_min <= spec.blob_radius_max &&
        std::isfinite(spec.blob_radius_max))) {
    fail("blob_radius must be [lo, hi] with 0 <= lo <= hi");
  }
  std::array<double, 256> sum{};
  for (const ClassConfusion& c : spec.confusion) {
    if (!IsProbability(c.rate)) {
      fail("confusion rates must be in [0, 1]");
    }
    if (c.from == c.to) {
      fail("a confusion must change the class");
    }
    sum[c.from] += c.rate;
    if (sum[c.from] > 1.0 + kRateSlack) {
      fail("the confusion rates of one class add up to more than 1");
    }
  }
}

}  // namespace

SegmentationModel::SegmentationModel(const SegmentationSpec& spec,
                                     const NavigableTable& navigable,
                                     uint8_t ground_class)
    : navigable_(navigable),
      ground_class_(ground_class),
      false_class_(spec.false_class),
      radius_min_(spec.blob_radius_min),
      radius_max_(spec.blob_radius_max),
      confusion_(256) {
  Validate(spec);
  if (spec.perfect()) {
    return;
  }
  const double s = spec.strength;
  flip_ = std::min(1.0, s * spec.flip);
  flip_gap_scale_ = GapScale(flip_);
  jitter_ = static_cast<int>(
      std::min(std::round(s * spec.jitter), static_cast<double>(kMaxJitter)));
  false_blobs_ = s * spec.false_blobs;
  missed_blobs_ = s * spec.missed_blobs;
  flicker_ = std::min(1.0, s * spec.flicker);
  for (const ClassConfusion& c : spec.confusion) {
    const double rate = std::min(1.0, s * c.rate);
    if (rate > 0.0) {
      ConfusionRow& row = confusion_[c.from];
      row.total += rate;
      row.to.push_back(c.to);
      row.cumulative.push_back(row.total);
    }
  }
  for (int c = 0; c < 256; ++c) {
    ConfusionRow& row = confusion_[c];
    if (row.total > 1.0) {
      // Strength pushed the class past certainty: keep the proportions.
      for (double& x : row.cumulative) {
        x /= row.total;
      }
      row.total = 1.0;
    }
    if (row.total > 0.0) {
      row.gap_scale = GapScale(row.total);
      confused_classes_.push_back(static_cast<uint8_t>(c));
    }
  }
  identity_ = flip_ == 0.0 && jitter_ == 0 && false_blobs_ == 0.0 &&
              missed_blobs_ == 0.0 && flicker_ == 0.0 &&
              confused_classes_.empty();
}

const cv::Mat& SegmentationModel::Apply(const cv::Mat& labels, Rng* rng) {
  if (identity_) {
    return labels;
  }
  if (labels.type() != CV_8UC1) {
    throw std::invalid_argument("segmentation: labels must be CV_8UC1");
  }
  // Every stage works in place on one continuous copy.
  labels.copyTo(out_);
  // Whole classes and regions first, then boundaries, then single pixels:
  // per-pixel errors jittered would grow into blobs of their own.
  if (flicker_ > 0.0) {
    Flicker(rng);
  }
  if (missed_blobs_ > 0.0) {
    PaintBlobs(missed_blobs_, /*missed=*/true, rng);
  }
  if (false_blobs_ > 0.0) {
    PaintBlobs(false_blobs_, /*missed=*/false, rng);
  }
  if (jitter_ > 0) {
    Jitter(rng);
  }
  if (!confused_classes_.empty()) {
    Confuse(rng);
  }
  if (flip_ > 0.0) {
    Flip(rng);
  }
  return out_;
}

void SegmentationModel::Flicker(Rng* rng) {
  if (!rng->Bernoulli(flicker_)) {
    return;
  }
  std::array<uint8_t, 256> candidates;
  int count = 0;
  for (uint8_t c : PresentClasses()) {
    if (!navigable_[c] && c != kSkyClass && c != ground_class_) {
      candidates[count++] = c;
    }
  }
  if (count == 0) {
    return;
  }
  const uint8_t gone = candidates[rng->UniformInt(count)];
  uint8_t* p = out_.data;
  const size_t n = out_.total();
  const uint8_t ground = ground_class_;
  for (size_t i = 0; i < n; ++i) {
    p[i] = p[i] == gone ? ground : p[i];  // A select, so it vectorises.
  }
}

void SegmentationModel::PaintBlobs(double expected, bool missed, Rng* rng) {
  // What a blob makes of each label: a missed blob takes obstacles (not
  // navigable, not sky) to the ground, a false blob takes navigable pixels
  // to false_class; the rest stays.
  std::array<uint8_t, 256> paint;
  for (int c = 0; c < 256; ++c) {
    const auto id = static_cast<uint8_t>(c);
    if (missed) {
      paint[c] = !navigable_[c] && id != kSkyClass ? ground_class_ : id;
    } else {
      paint[c] = navigable_[c] ? false_class_ : id;
    }
  }
  const int count = Poisson(expected, rng);
  const double w = out_.cols;
  const double h = out_.rows;
  for (int b = 0; b < count; ++b) {
    const double cx = rng->Uniform(0.0, w);
    const double cy = rng->Uniform(0.0, h);
    const double r = rng->Uniform(radius_min_, radius_max_);
    // Rows and columns whose pixel centres (+0.5) fall in the disc, clamped
    // in double first so that a huge radius cannot overflow the casts.
    const int v0 = static_cast<int>(std::max(0.0, std::ceil(cy - r - 0.5)));
    const int v1 =
        static_cast<int>(std::min(h - 1.0, std::floor(cy + r - 0.5)));
    for (int v = v0; v <= v1; ++v) {
      const double dy = v + 0.5 - cy;
      const double half = std::sqrt(std::max(0.0, r * r - dy * dy));
      const int u0 =
          static_cast<int>(std::max(0.0, std::ceil(cx - half - 0.5)));
      const int u1 =
          static_cast<int>(std::min(w - 1.0, std::floor(cx + half - 0.5)));
      uint8_t* row = out_.ptr<uint8_t>(v);
      for (int u = u0; u <= u1; ++u) {
        row[u] = paint[row[u]];
      }
    }
  }
}

// Marks the pixels of one source row whose row window stays inside their
// run.
void SegmentationModel::MarkUniformRow(const uint8_t* row,
                                       uint8_t* mark) const {
  const int w = out_.cols;
  const int j = jitter_;
  for (int a = 0; a < w;) {
    const int end = static_cast<int>(RunEnd(row, a, w));
    // In the run [a, end), the pixels whose clamped window [u - j, u + j]
    // stays inside it.
    const int lo = std::min(a == 0 ? 0 : a + j, end);
    const int hi = std::max(end == w ? end : end - j, lo);
    std::fill(mark + a, mark + lo, 0);
    std::fill(mark + lo, mark + hi, 1);
    std::fill(mark + hi, mark + end, 0);
    a = end;
  }
}

// Jitters the pixels of row r whose window is not uniform.
void SegmentationModel::JitterRow(int r, Rng* rng) {
  const int w = out_.cols;
  const int h = out_.rows;
  const int j = jitter_;
  const uint64_t span = 2 * static_cast<uint64_t>(j) + 1;
  // The pixels of row r that may change, as a byte mask: mostly 0, so
  // it is scanned eight bytes at a time.
  const int first = std::max(0, r - j);
  const int* __restrict start = run_start_.data();
  uint8_t* __restrict may_change = may_change_.data();
  for (int u = 0; u < w; ++u) {
    may_change[u] = start[u] > first;
  }
  uint8_t* out = out_.ptr<uint8_t>(r);
  for (int u = 0; u < w;) {
    const int end = static_cast<int>(RunEnd(may_change, u, w));
    if (may_change[u] == 0) {
      u = end;
      continue;
    }
    for (; u < end; ++u) {
      // Multiply-shift on each 32-bit half: offsets uniform in [-j, j]
      // to within (2j + 1) / 2^32.
      const uint64_t bits = rng->NextU64();
      const int dx =
          static_cast<int>(((bits & 0xffffffffULL) * span) >> 32) - j;
      const int dy = static_cast<int>(((bits >> 32) * span) >> 32) - j;
      out[u] = source_.ptr<uint8_t>(
          std::clamp(r + dy, 0, h - 1))[std::clamp(u + dx, 0, w - 1)];
    }
  }
}

void SegmentationModel::Jitter(Rng* rng) {
  const int w = out_.cols;
  const int h = out_.rows;
  const int j = jitter_;
  out_.copyTo(source_);
  // A pixel's clamped (2j + 1)^2 window is uniform when every row of it is
  // uniform along the row window and those rows share one label. Rows are
  // read once, top to bottom: row_uniform_ marks, for this row and the one
  // before, the pixels whose row window stays inside their run, and
  // run_start_[u] is the first row of the current vertical run of such
  // pixels of one label in column u (kNoRun if the current pixel is not
  // one). Row r's pixels are decided once row min(r + j, h - 1) is read:
  // uniform iff that run started by row max(0, r - j).
  run_start_.assign(w, kNoRun);
  row_uniform_.assign(2 * static_cast<size_t>(w), 0);
  may_change_.resize(w);
  for (int v = 0; v < h; ++v) {
    uint8_t* mark = &row_uniform_[(v & 1) * static_cast<size_t>(w)];
    MarkUniformRow(source_.ptr<uint8_t>(v), mark);
    // Row 0 finds the marks above all 0, so every run starts there. Byte
    // pointers may alias anything; __restrict lets the selects vectorise.
    const uint8_t* __restrict here = mark;
    const uint8_t* __restrict above =
        &row_uniform_[((v + 1) & 1) * static_cast<size_t>(w)];
    const uint8_t* __restrict row = source_.ptr<uint8_t>(v);
    const uint8_t* __restrict row_above =
        source_.ptr<uint8_t>(std::max(v - 1, 0));
    int* __restrict start = run_start_.data();
    for (int u = 0; u < w; ++u) {
      const bool continues = (above[u] & (row[u] == row_above[u])) != 0;
      start[u] = here[u] == 0 ? kNoRun : (continues ? start[u] : v);
    }
    if (v - j >= 0) {
      JitterRow(v - j, rng);
    }
  }
  for (int r = std::max(0, h - j); r < h; ++r) {
    JitterRow(r, rng);
  }
}

void SegmentationModel::Confuse(Rng* rng) {
  // Per confused class, how many more of its pixels stay before the next
  // one changes (-1 for the other classes): geometric gaps over a class's
  // own pixels are its per-pixel trials, with one draw per change. The
  // image is walked by runs of one label, each pixel once, so confusions
  // do not chain.
  std::array<int64_t, 256> countdown;
  countdown.fill(-1);
  for (uint8_t c : confused_classes_) {
    countdown[c] = Gap(confusion_[c].gap_scale, rng);
  }
  uint8_t* p = out_.data;
  const size_t n = out_.total();
  for (size_t i = 0; i < n;) {
    const size_t end = RunEnd(p, i, n);
    const uint8_t c = p[i];
    int64_t& k = countdown[c];
    if (k >= 0) {
      const ConfusionRow& row = confusion_[c];
      // `at` is the first pixel of the run not yet passed over.
      size_t at = i;
      while (k < static_cast<int64_t>(end - at)) {
        at += k;
        size_t target = 0;
        if (row.to.size() > 1) {
          const double u = rng->Uniform() * row.total;
          while (target + 1 < row.to.size() && u >= row.cumulative[target]) {
            ++target;
          }
        }
        p[at++] = row.to[target];
        k = Gap(row.gap_scale, rng);
      }
      k -= static_cast<int64_t>(end - at);
    }
    i = end;
  }
}

void SegmentationModel::Flip(Rng* rng) {
  const std::vector<uint8_t>& present = PresentClasses();
  const int others = static_cast<int>(present.size()) - 1;
  if (others <= 0) {
    return;
  }
  // The k-th of the other classes is present[k], skipping the pixel's own.
  std::array<int, 256> index{};
  for (int k = 0; k <= others; ++k) {
    index[present[k]] = k;
  }
  // One 64-bit draw per flipped pixel: its high 32 bits give the gap from
  // the last flipped pixel, its low 32 bits the new class. A 32-bit
  // uniform truncates the geometric tail beyond probability e^-22 and
  // biases the class by at most 255 / 2^32, both far below what a test of
  // any length could see.
  uint8_t* p = out_.data;
  const auto n = static_cast<int64_t>(out_.total());
  const auto others_u = static_cast<uint64_t>(others);
  for (int64_t i = -1;;) {
    const uint64_t bits = rng->NextU64();
    const double u = (static_cast<double>(bits >> 32) + 0.5) * 0x1.0p-32;
    // log(u) * scale >= 0, so truncation is the floor.
    const double gap = std::log(u) * flip_gap_scale_;
    if (!(gap < static_cast<double>(n - 1 - i))) {
      break;
    }
    i += 1 + static_cast<int64_t>(gap);
    const auto k = static_cast<int>(((bits & 0xffffffffULL) * others_u) >> 32);
    // Arithmetic, not a branch: the comparison is a coin toss.
    p[i] = present[k + static_cast<int>(k >= index[p[i]])];
  }
}

const std::vector<uint8_t>& SegmentationModel::PresentClasses() {
  std::array<bool, 256> seen{};
  const uint8_t* p = out_.data;
  const size_t n = out_.total();
  for (size_t i = 0; i < n; i = RunEnd(p, i, n)) {
    seen[p[i]] = true;
  }
  present_.clear();
  for (int c = 0; c < 256; ++c) {
    if (seen[c]) {
      present_.push_back(static_cast<uint8_t>(c));
    }
  }
  return present_;
}

}  // namespace povbench
