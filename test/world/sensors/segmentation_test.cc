// The segmentation model Gamma against expectations derived by hand: each
// noise model's changed fraction (or area) within a few standard errors of
// the sampling, the identity at strength 0, reproducibility, and the
// parser's checks.
#include "world/sensors/segmentation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "world/scenario/semantic_classes.h"
#include "world/sensors/sensor_specs.h"

namespace povbench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kW = 640;
constexpr int kH = 480;
const uint8_t kGrass = *FindClassId("grass");
const uint8_t kRoad = *FindClassId("road");
const uint8_t kTree = *FindClassId("tree");
const uint8_t kRock = *FindClassId("rock");
const uint8_t kBush = *FindClassId("bush");

// Grass and road are navigable; grass is the ground.
NavigableTable Navigable() {
  NavigableTable t{};
  t[kGrass] = true;
  t[kRoad] = true;
  return t;
}

SegmentationModel Model(const SegmentationSpec& spec) {
  return SegmentationModel(spec, Navigable(), kGrass);
}

SegmentationSpec Noisy() {
  SegmentationSpec spec;
  spec.model = "noisy";
  return spec;
}

// Every model on at moderate strength.
SegmentationSpec AllOn() {
  SegmentationSpec spec = Noisy();
  spec.flip = 0.02;
  spec.jitter = 2;
  spec.false_blobs = 1.0;
  spec.missed_blobs = 1.0;
  spec.confusion = {{kTree, kRock, 0.05}};
  spec.flicker = 0.1;
  return spec;
}

// `left` in columns [0, boundary), `right` in the rest.
cv::Mat Columns(uint8_t left, uint8_t right, int boundary = kW / 2) {
  cv::Mat m(kH, kW, CV_8U, cv::Scalar(right));
  m.colRange(0, boundary).setTo(left);
  return m;
}

// `top` in rows [0, boundary), `bottom` in the rest.
cv::Mat Rows(uint8_t top, uint8_t bottom, int boundary = kH / 2) {
  cv::Mat m(kH, kW, CV_8U, cv::Scalar(bottom));
  m.rowRange(0, boundary).setTo(top);
  return m;
}

// Sky above grass with trunks, rocks and a road: many boundaries.
cv::Mat ForestLike() {
  cv::Mat m = Rows(kSkyClass, kGrass, 200);
  m(cv::Rect(250, 300, 140, 180)).setTo(kRoad);
  for (int u = 10; u + 12 < kW; u += 45) {
    m(cv::Rect(u, 80 + u % 60, 12, 280 - u % 60)).setTo(kTree);
  }
  for (int u = 30; u + 30 < kW; u += 120) {
    m(cv::Rect(u, 330, 30, 20)).setTo(kRock);
  }
  return m;
}

int Changed(const cv::Mat& a, const cv::Mat& b) {
  return cv::countNonZero(a != b);
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && Changed(a, b) == 0;
}

// Whether `rng` is where a fresh stream of `seed` is (nothing was drawn).
bool Untouched(Rng rng, uint64_t seed) {
  Rng fresh(seed);
  return rng.NextU64() == fresh.NextU64();
}

TEST(SegmentationModel, PerfectReturnsTheInputWithoutCopyingOrDrawing) {
  const cv::Mat in = ForestLike();
  SegmentationSpec spec = AllOn();
  spec.model = "perfect";  // All off, whatever the fields say.
  SegmentationModel model = Model(spec);
  Rng rng(5);
  const cv::Mat& out = model.Apply(in, &rng);
  EXPECT_EQ(&out, &in);
  EXPECT_EQ(out.data, in.data);
  EXPECT_TRUE(model.identity());
  EXPECT_TRUE(Untouched(rng, 5));
}

TEST(SegmentationModel, StrengthZeroIsTheIdentityForEachModel) {
  std::vector<SegmentationSpec> specs(6, Noisy());
  specs[0].flip = 0.3;
  specs[1].jitter = 4;
  specs[2].false_blobs = 20.0;
  specs[3].missed_blobs = 20.0;
  specs[4].confusion = {{kTree, kRock, 0.5}};
  specs[5].flicker = 1.0;
  specs.push_back(AllOn());
  const cv::Mat in = ForestLike();
  for (size_t i = 0; i < specs.size(); ++i) {
    SegmentationSpec spec = specs[i];
    // On at strength 1: it does change the frame (so the test means
    // something), then at strength 0 it does not.
    SegmentationModel on = Model(spec);
    Rng rng_on(3);
    EXPECT_FALSE(Same(on.Apply(in, &rng_on), in)) << "spec " << i;
    spec.strength = 0.0;
    SegmentationModel off = Model(spec);
    Rng rng(3);
    const cv::Mat& out = off.Apply(in, &rng);
    EXPECT_TRUE(Same(out, in)) << "spec " << i;
    EXPECT_EQ(out.data, in.data) << "spec " << i;
    EXPECT_TRUE(Untouched(rng, 3)) << "spec " << i;
  }
}

TEST(SegmentationModel, NoisyWithEveryModelOffIsTheIdentity) {
  SegmentationModel model = Model(Noisy());
  EXPECT_TRUE(model.identity());
  const cv::Mat in = ForestLike();
  Rng rng(1);
  EXPECT_EQ(&model.Apply(in, &rng), &in);
}

TEST(SegmentationModel, FlipChangesTheFractionPOfATwoClassImage) {
  constexpr double kP = 0.1;
  constexpr int kFrames = 10;
  SegmentationSpec spec = Noisy();
  spec.flip = kP;
  SegmentationModel model = Model(spec);
  const cv::Mat in = Columns(kGrass, kTree);
  Rng rng(11);
  double changed = 0.0;
  for (int f = 0; f < kFrames; ++f) {
    const cv::Mat& out = model.Apply(in, &rng);
    changed += Changed(out, in);
    // With two classes a flip can only go to the other one.
    EXPECT_EQ(cv::countNonZero((out != kGrass) & (out != kTree)), 0);
  }
  const double n = static_cast<double>(kFrames) * kW * kH;
  EXPECT_NEAR(changed / n, kP, 5.0 * std::sqrt(kP * (1 - kP) / n));
}

TEST(SegmentationModel, FlipDrawsUniformlyAmongTheOtherClassesPresent) {
  // Three stripes; a flipped grass pixel becomes road or tree, 1/2 each.
  cv::Mat in(kH, kW, CV_8U, cv::Scalar(kGrass));
  in.colRange(200, 400).setTo(kRoad);
  in.colRange(400, kW).setTo(kTree);
  SegmentationSpec spec = Noisy();
  spec.flip = 0.3;
  SegmentationModel model = Model(spec);
  Rng rng(2);
  const cv::Mat out = model.Apply(in, &rng).clone();
  const cv::Mat grass_part = out.colRange(0, 200);
  const double to_road = cv::countNonZero(grass_part == kRoad);
  const double to_tree = cv::countNonZero(grass_part == kTree);
  const double flipped = to_road + to_tree;
  EXPECT_NEAR(flipped / (200.0 * kH), 0.3, 0.01);
  EXPECT_NEAR(to_road / flipped, 0.5, 5.0 * std::sqrt(0.25 / flipped));
  EXPECT_EQ(cv::countNonZero(out == kRock), 0);  // Not present, never drawn.
}

TEST(SegmentationModel, FlipLeavesASingleClassFrame) {
  SegmentationSpec spec = Noisy();
  spec.flip = 0.5;
  SegmentationModel model = Model(spec);
  const cv::Mat in(kH, kW, CV_8U, cv::Scalar(kGrass));
  Rng rng(4);
  EXPECT_TRUE(Same(model.Apply(in, &rng), in));
}

TEST(SegmentationModel, StrengthScalesFlipAndSaturatesAtOne) {
  const cv::Mat in = Columns(kGrass, kTree);
  const double n = static_cast<double>(kW) * kH;
  SegmentationSpec spec = Noisy();
  spec.flip = 0.05;
  spec.strength = 2.0;
  SegmentationModel doubled = Model(spec);
  Rng rng(6);
  EXPECT_NEAR(Changed(doubled.Apply(in, &rng), in) / n, 0.1,
              5.0 * std::sqrt(0.09 / n));
  spec.flip = 0.6;  // 1.2, taken as 1: every pixel flips.
  SegmentationModel saturated = Model(spec);
  EXPECT_EQ(Changed(saturated.Apply(in, &rng), in), kW * kH);
}

TEST(SegmentationModel, JitterLeavesAUniformImageAndDrawsNothing) {
  SegmentationSpec spec = Noisy();
  spec.jitter = 3;
  SegmentationModel model = Model(spec);
  const cv::Mat in(kH, kW, CV_8U, cv::Scalar(kTree));
  Rng rng(8);
  EXPECT_TRUE(Same(model.Apply(in, &rng), in));
  EXPECT_TRUE(Untouched(rng, 8));
}

// The changed fraction of each column over frames of `in` (the boundary
// between columns kW / 2 - 1 and kW / 2 unless `in` says otherwise).
std::vector<double> ChangedPerColumn(const cv::Mat& in, int jitter,
                                     double strength, int frames) {
  SegmentationSpec spec = Noisy();
  spec.jitter = jitter;
  spec.strength = strength;
  SegmentationModel model = Model(spec);
  Rng rng(9);
  cv::Mat counts = cv::Mat::zeros(1, in.cols, CV_32S);
  cv::Mat column_sums;
  for (int f = 0; f < frames; ++f) {
    const cv::Mat diff = (model.Apply(in, &rng) != in) / 255;
    cv::reduce(diff, column_sums, 0, cv::REDUCE_SUM, CV_32S);
    counts += column_sums;
  }
  std::vector<double> fraction(in.cols);
  for (int u = 0; u < in.cols; ++u) {
    fraction[u] = counts.at<int>(u) / (static_cast<double>(frames) * in.rows);
  }
  return fraction;
}

TEST(SegmentationModel, JitterChangesOnlyPixelsWithinJOfAStraightBoundary) {
  // A pixel k columns beside the boundary (k = 0 touching it) takes the
  // other label iff dx crosses the boundary: dx >= k + 1 on the left,
  // dx <= -(k + 1) on the right, probability (j - k) / (2j + 1) for k < j
  // and 0 beyond. Over the image: h j (j + 1) / (2j + 1) pixels a frame.
  constexpr int kJ = 3;
  constexpr int kFrames = 200;
  const std::vector<double> fraction =
      ChangedPerColumn(Columns(kGrass, kTree), kJ, 1.0, kFrames);
  const double tolerance = 5.0 * std::sqrt(0.25 / (kFrames * kH));
  double total = 0.0;
  for (int u = 0; u < kW; ++u) {
    const int k = u < kW / 2 ? kW / 2 - 1 - u : u - kW / 2;
    const double expected = k < kJ ? (kJ - k) / (2.0 * kJ + 1.0) : 0.0;
    if (expected == 0.0) {
      EXPECT_EQ(fraction[u], 0.0) << "column " << u;
    } else {
      EXPECT_NEAR(fraction[u], expected, tolerance) << "column " << u;
    }
    total += fraction[u] * kH;
  }
  EXPECT_NEAR(total, kH * kJ * (kJ + 1.0) / (2.0 * kJ + 1.0), 0.01 * total);
}

TEST(SegmentationModel, JitterMovesHorizontalBoundariesByDy) {
  // The same law along rows: row k beside the boundary changes with
  // probability (j - k) / (2j + 1).
  constexpr int kJ = 2;
  constexpr int kFrames = 100;
  SegmentationSpec spec = Noisy();
  spec.jitter = kJ;
  SegmentationModel model = Model(spec);
  const cv::Mat in = Rows(kSkyClass, kGrass);
  Rng rng(10);
  std::vector<double> fraction(kH, 0.0);
  for (int f = 0; f < kFrames; ++f) {
    const cv::Mat diff = model.Apply(in, &rng) != in;
    for (int v = 0; v < kH; ++v) {
      fraction[v] +=
          cv::countNonZero(diff.row(v)) / static_cast<double>(kFrames * kW);
    }
  }
  const double tolerance = 5.0 * std::sqrt(0.25 / (kFrames * kW));
  for (int v = 0; v < kH; ++v) {
    const int k = v < kH / 2 ? kH / 2 - 1 - v : v - kH / 2;
    const double expected = k < kJ ? (kJ - k) / (2.0 * kJ + 1.0) : 0.0;
    EXPECT_NEAR(fraction[v], expected, expected == 0.0 ? 0.0 : tolerance)
        << "row " << v;
  }
}

TEST(SegmentationModel, JitterClampsDisplacementsToTheImage) {
  // Column 0 alone is grass. Column 0 changes iff dx >= 1 (3/7 for j = 3);
  // column c >= 1 iff clamp(c + dx) = 0, i.e. dx <= -c: (j + 1 - c) / 7.
  const std::vector<double> fraction =
      ChangedPerColumn(Columns(kGrass, kTree, 1), 3, 1.0, 200);
  const double tolerance = 5.0 * std::sqrt(0.25 / (200 * kH));
  EXPECT_NEAR(fraction[0], 3.0 / 7.0, tolerance);
  EXPECT_NEAR(fraction[1], 3.0 / 7.0, tolerance);
  EXPECT_NEAR(fraction[2], 2.0 / 7.0, tolerance);
  EXPECT_NEAR(fraction[3], 1.0 / 7.0, tolerance);
  EXPECT_EQ(fraction[4], 0.0);
}

// Jitter straight from its definition: every pixel whose clamped window
// holds another label draws (dx, dy) from one 64-bit draw, in raster order.
cv::Mat DirectJitter(const cv::Mat& in, int j, Rng* rng) {
  cv::Mat out = in.clone();
  const uint64_t span = 2 * static_cast<uint64_t>(j) + 1;
  for (int v = 0; v < in.rows; ++v) {
    for (int u = 0; u < in.cols; ++u) {
      bool uniform = true;
      for (int dv = -j; dv <= j && uniform; ++dv) {
        for (int du = -j; du <= j && uniform; ++du) {
          uniform = in.at<uint8_t>(std::clamp(v + dv, 0, in.rows - 1),
                                   std::clamp(u + du, 0, in.cols - 1)) ==
                    in.at<uint8_t>(v, u);
        }
      }
      if (!uniform) {
        const uint64_t bits = rng->NextU64();
        const int dx = static_cast<int>(((bits & 0xffffffffULL) * span) >> 32);
        const int dy = static_cast<int>(((bits >> 32) * span) >> 32);
        out.at<uint8_t>(v, u) =
            in.at<uint8_t>(std::clamp(v + dy - j, 0, in.rows - 1),
                           std::clamp(u + dx - j, 0, in.cols - 1));
      }
    }
  }
  return out;
}

TEST(SegmentationModel, JitterMatchesItsDefinitionExactly) {
  // Random blocky images, small enough that some windows cover them whole.
  Rng scene(30);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + scene.UniformInt(50);
    const int h = 1 + scene.UniformInt(30);
    cv::Mat in(h, w, CV_8U, cv::Scalar(kGrass));
    for (int k = scene.UniformInt(6); k > 0; --k) {
      const int x = scene.UniformInt(w);
      const int y = scene.UniformInt(h);
      in(cv::Rect(x, y, 1 + scene.UniformInt(w - x),
                  1 + scene.UniformInt(h - y)))
          .setTo(static_cast<uint8_t>(scene.UniformInt(4)));
    }
    const int j = 1 + scene.UniformInt(trial % 4 == 0 ? 60 : 4);
    SegmentationSpec spec = Noisy();
    spec.jitter = j;
    SegmentationModel model = Model(spec);
    Rng fast(trial);
    Rng direct(trial);
    EXPECT_TRUE(Same(model.Apply(in, &fast), DirectJitter(in, j, &direct)))
        << "trial " << trial << ": " << w << " x " << h << ", j " << j;
    EXPECT_EQ(fast.NextU64(), direct.NextU64()) << "trial " << trial;
  }
}

TEST(SegmentationModel, StrengthRoundsTheScaledJitter) {
  // j = 2 at strength 0.5 is jitter 1: only the two columns touching the
  // boundary change, each with probability 1/3.
  const std::vector<double> fraction =
      ChangedPerColumn(Columns(kGrass, kTree), 2, 0.5, 100);
  const double tolerance = 5.0 * std::sqrt(0.25 / (100 * kH));
  EXPECT_NEAR(fraction[kW / 2 - 1], 1.0 / 3.0, tolerance);
  EXPECT_NEAR(fraction[kW / 2], 1.0 / 3.0, tolerance);
  EXPECT_EQ(fraction[kW / 2 - 2], 0.0);
  EXPECT_EQ(fraction[kW / 2 + 1], 0.0);
}

// The expected area of a disc clipped to the w x h image, its centre
// uniform over the image and its radius uniform in [a, b] (b <= w, h):
// averaging the image's overlap with itself shifted by d,
// (w - |dx|)(h - |dy|) / (w h), over the disc |d| <= r gives
// pi r^2 - (4/3) r^3 (1/w + 1/h) + r^4 / (2 w h), since the disc's
// integrals of |dx| and of |dx| |dy| are 4 r^3 / 3 and r^4 / 2.
double RadiusMoment(double a, double b, int k) {
  return a == b
             ? std::pow(a, k)
             : (std::pow(b, k + 1) - std::pow(a, k + 1)) / ((k + 1) * (b - a));
}

double ExpectedBlobArea(double a, double b) {
  return kPi * RadiusMoment(a, b, 2) -
         4.0 / 3.0 * RadiusMoment(a, b, 3) * (1.0 / kW + 1.0 / kH) +
         RadiusMoment(a, b, 4) / (2.0 * kW * kH);
}

// The expected pixels a frame of Poisson(lambda) blobs covers. A pixel x
// lies in a blob with probability q(x) = E[area of the centres within r of
// x] / (w h), so in k blobs with probability 1 - exp(-lambda q(x)) ~
// lambda q - (lambda q)^2 / 2. Summed over the pixels: lambda times the
// area above, less the overlaps, (lambda^2 / 2) (pi E[r^2])^2 / (w h) (its
// clipping at the edges, a few % of 1 %, is left out).
double ExpectedCovered(double lambda, double a, double b) {
  const double mean_area = kPi * RadiusMoment(a, b, 2);
  return lambda * ExpectedBlobArea(a, b) -
         lambda * lambda * mean_area * mean_area / (2.0 * kW * kH);
}

// The tolerance on the mean over `frames` frames: 5 standard errors (the
// variance of a Poisson sum of areas is at most lambda E[(pi r^2)^2]) and
// 0.1 % for the terms ExpectedCovered leaves out.
double CoveredTolerance(double lambda, double a, double b, int frames) {
  const double sd =
      std::sqrt(lambda * kPi * kPi * RadiusMoment(a, b, 4) / frames);
  return 5.0 * sd + 0.001 * ExpectedCovered(lambda, a, b);
}

// Mean pixels changed per frame, over `frames` frames.
double MeanChanged(SegmentationModel& model, const cv::Mat& in, int frames,
                   uint64_t seed) {
  Rng rng(seed);
  double changed = 0.0;
  for (int f = 0; f < frames; ++f) {
    changed += Changed(model.Apply(in, &rng), in);
  }
  return changed / frames;
}

TEST(SegmentationModel, FalseBlobsPaintTheirExpectedArea) {
  // About pi r^2 a blob: 1218 of 1257 pixels at r = 20, the rest clipped.
  constexpr double kLambda = 4.0;
  constexpr int kFrames = 2500;
  const cv::Mat in(kH, kW, CV_8U, cv::Scalar(kGrass));
  for (const auto& [a, b] : {std::pair{20.0, 20.0}, std::pair{8.0, 40.0}}) {
    SegmentationSpec spec = Noisy();
    spec.false_blobs = kLambda;
    spec.blob_radius_min = a;
    spec.blob_radius_max = b;
    SegmentationModel model = Model(spec);
    EXPECT_NEAR(MeanChanged(model, in, kFrames, 12),
                ExpectedCovered(kLambda, a, b),
                CoveredTolerance(kLambda, a, b, kFrames))
        << "radius [" << a << ", " << b << "]";
    Rng rng(1);
    const cv::Mat& out = model.Apply(in, &rng);
    EXPECT_EQ(cv::countNonZero((out != kGrass) & (out != kRock)), 0);
  }
}

TEST(SegmentationModel, FalseBlobsPaintOnlyNavigablePixels) {
  // Grass and road are painted with the false class (here bush); the tree
  // half never changes.
  cv::Mat in = Columns(kTree, kGrass);
  in.rowRange(0, 100).colRange(kW / 2, kW).setTo(kRoad);
  SegmentationSpec spec = Noisy();
  spec.false_blobs = 10.0;
  spec.false_class = kBush;
  SegmentationModel model = Model(spec);
  Rng rng(13);
  int painted = 0;
  for (int f = 0; f < 20; ++f) {
    const cv::Mat& out = model.Apply(in, &rng);
    EXPECT_TRUE(Same(out.colRange(0, kW / 2), in.colRange(0, kW / 2)));
    const cv::Mat diff = out != in;
    EXPECT_EQ(cv::countNonZero(diff & (out != kBush)), 0);
    painted += cv::countNonZero(diff);
  }
  EXPECT_GT(painted, 0);
}

TEST(SegmentationModel, MissedBlobsRepaintObstaclesWithTheGround) {
  constexpr double kLambda = 4.0;
  constexpr int kFrames = 2500;
  SegmentationSpec spec = Noisy();
  spec.missed_blobs = kLambda;
  spec.blob_radius_min = spec.blob_radius_max = 20.0;
  SegmentationModel model = Model(spec);
  const cv::Mat trees(kH, kW, CV_8U, cv::Scalar(kTree));
  EXPECT_NEAR(MeanChanged(model, trees, kFrames, 14),
              ExpectedCovered(kLambda, 20.0, 20.0),
              CoveredTolerance(kLambda, 20.0, 20.0, kFrames));
  // Sky, grass and road are never touched; trees only become grass.
  cv::Mat mixed = Rows(kSkyClass, kTree, 160);
  mixed.rowRange(320, kH).setTo(kRoad);
  mixed.rowRange(320, kH).colRange(0, 100).setTo(kGrass);
  Rng rng(15);
  int repainted = 0;
  for (int f = 0; f < 50; ++f) {
    const cv::Mat& out = model.Apply(mixed, &rng);
    const cv::Mat diff = out != mixed;
    EXPECT_EQ(cv::countNonZero(diff & (mixed != kTree)), 0);
    EXPECT_EQ(cv::countNonZero(diff & (out != kGrass)), 0);
    repainted += cv::countNonZero(diff);
  }
  EXPECT_GT(repainted, 0);
}

TEST(SegmentationModel, ConfusionChangesTheRateOfTheFromPixels) {
  const cv::Mat in = Columns(kTree, kGrass);
  const double trees = kW / 2.0 * kH;
  struct Case {
    std::vector<ClassConfusion> confusion;
    double strength;
    double to_rock;  // Expected fractions of the tree pixels.
    double to_bush;
  };
  const Case cases[] = {
      {{{kTree, kRock, 0.2}}, 1.0, 0.2, 0.0},
      {{{kTree, kRock, 0.1}, {kTree, kBush, 0.3}}, 1.0, 0.1, 0.3},
      {{{kTree, kRock, 0.2}}, 2.0, 0.4, 0.0},
      // 0.4 and min(1, 1.2) add up to 1.4, scaled down to add up to 1.
      {{{kTree, kRock, 0.1}, {kTree, kBush, 0.3}}, 4.0, 0.4 / 1.4, 1.0 / 1.4},
  };
  for (const Case& c : cases) {
    SegmentationSpec spec = Noisy();
    spec.confusion = c.confusion;
    spec.strength = c.strength;
    SegmentationModel model = Model(spec);
    Rng rng(16);
    const cv::Mat& out = model.Apply(in, &rng);
    EXPECT_TRUE(Same(out.colRange(kW / 2, kW), in.colRange(kW / 2, kW)));
    const cv::Mat tree_part = out.colRange(0, kW / 2);
    for (const auto& [cls, p] :
         {std::pair{kRock, c.to_rock}, std::pair{kBush, c.to_bush}}) {
      EXPECT_NEAR(cv::countNonZero(tree_part == cls) / trees, p,
                  5.0 * std::sqrt(p * (1 - p) / trees) + 1e-12)
          << "strength " << c.strength << ", class " << int{cls};
    }
  }
}

TEST(SegmentationModel, FlickerDropsOneObstacleClassInAFractionOfFrames) {
  // Small frames: sky, tree, rock, grass (ground) and road. A flickering
  // frame loses all of the tree or all of the rock (1/2 each) to grass.
  constexpr double kF = 0.3;
  constexpr int kFrames = 4000;
  cv::Mat in(48, 64, CV_8U, cv::Scalar(kGrass));
  in.rowRange(0, 12).setTo(kSkyClass);
  in(cv::Rect(5, 12, 10, 30)).setTo(kTree);
  in(cv::Rect(30, 30, 10, 10)).setTo(kRock);
  in(cv::Rect(50, 20, 14, 28)).setTo(kRoad);
  const int tree_pixels = cv::countNonZero(in == kTree);
  const int rock_pixels = cv::countNonZero(in == kRock);
  SegmentationSpec spec = Noisy();
  spec.flicker = kF;
  SegmentationModel model = Model(spec);
  Rng rng(17);
  int tree_gone = 0;
  int rock_gone = 0;
  for (int f = 0; f < kFrames; ++f) {
    const cv::Mat& out = model.Apply(in, &rng);
    const int changed = Changed(out, in);
    if (changed == 0) {
      continue;
    }
    const cv::Mat diff = out != in;
    ASSERT_EQ(cv::countNonZero(diff & (out != kGrass)), 0);
    if (cv::countNonZero(out == kTree) == 0) {
      ASSERT_EQ(changed, tree_pixels);
      ++tree_gone;
    } else {
      ASSERT_EQ(cv::countNonZero(out == kRock), 0);
      ASSERT_EQ(changed, rock_pixels);
      ++rock_gone;
    }
  }
  const double flickered = tree_gone + rock_gone;
  EXPECT_NEAR(flickered / kFrames, kF,
              5.0 * std::sqrt(kF * (1 - kF) / kFrames));
  EXPECT_NEAR(tree_gone / flickered, 0.5, 5.0 * std::sqrt(0.25 / flickered));
}

TEST(SegmentationModel, FlickerNeverDropsTheGroundOrANavigableClass) {
  // Road alone is navigable: grass (the ground) is not, yet only the tree
  // may vanish.
  NavigableTable road_only{};
  road_only[kRoad] = true;
  SegmentationSpec spec = Noisy();
  spec.flicker = 1.0;
  SegmentationModel model(spec, road_only, kGrass);
  cv::Mat in = Columns(kRoad, kGrass);
  in(cv::Rect(400, 100, 20, 200)).setTo(kTree);
  Rng rng(18);
  for (int f = 0; f < 20; ++f) {
    const cv::Mat& out = model.Apply(in, &rng);
    EXPECT_EQ(cv::countNonZero(out == kTree), 0);
    EXPECT_EQ(Changed(out, in), 20 * 200);
  }
}

TEST(SegmentationModel, TheSameSeedGivesTheSameFrame) {
  const cv::Mat in = ForestLike();
  SegmentationModel a = Model(AllOn());
  SegmentationModel b = Model(AllOn());
  Rng rng_a(21);
  Rng rng_b(21);
  Rng rng_c(22);
  for (int f = 0; f < 5; ++f) {
    const cv::Mat out_a = a.Apply(in, &rng_a).clone();
    EXPECT_TRUE(Same(b.Apply(in, &rng_b), out_a));
    EXPECT_FALSE(Same(b.Apply(in, &rng_c), out_a));
  }
}

TEST(SegmentationModel, LeavesItsInputAndReadsRegionsOfInterest) {
  cv::Mat big(kH + 20, kW + 20, CV_8U, cv::Scalar(kRock));
  cv::Mat in = big(cv::Rect(10, 10, kW, kH));
  ForestLike().copyTo(in);
  const cv::Mat before = big.clone();
  SegmentationModel model = Model(AllOn());
  Rng rng(23);
  const cv::Mat& out = model.Apply(in, &rng);
  EXPECT_TRUE(Same(big, before));
  EXPECT_EQ(out.size(), in.size());
  EXPECT_LT(Changed(out, in), kW * kH / 10);
}

TEST(SegmentationModel, RejectsASpecOutOfRange) {
  SegmentationSpec spec = Noisy();
  spec.flip = 1.5;
  EXPECT_THROW(Model(spec), std::invalid_argument);
  spec = Noisy();
  spec.confusion = {{kTree, kRock, 0.6}, {kTree, kBush, 0.6}};
  EXPECT_THROW(Model(spec), std::invalid_argument);
  spec = Noisy();
  spec.blob_radius_min = 10.0;
  spec.blob_radius_max = 5.0;
  EXPECT_THROW(Model(spec), std::invalid_argument);
}

// The InputError of parsing `text` as a suite's segmentation object.
InputError ParseError(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  try {
    ParseSegmentation(JsonNode(j, "suite.json", "segmentation"));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError("", "", "");
}

TEST(SegmentationParse, ErrorsNameTheJsonPath) {
  struct Case {
    const char* text;
    const char* place;
    const char* problem;  // A part of it.
  };
  const Case cases[] = {
      {R"({"model": "noisy", "flop": 0.1})", "segmentation.flop",
       "unknown key"},
      {R"({"model": "noisy", "confusion": [{"from": "tree", "to": "rock",
          "rate": 1.5}]})",
       "segmentation.confusion[0].rate", "[0, 1]"},
      {R"({"model": "noisy", "flip": 1.5})", "segmentation.flip", "[0, 1]"},
      {R"({"model": "noisy", "flicker": -0.1})", "segmentation.flicker",
       "[0, 1]"},
      {R"({"model": "noisy", "false_class": "boulder"})",
       "segmentation.false_class", "unknown class \"boulder\""},
      {R"({"model": "noisy", "confusion": [{"from": "tree", "to": "boulder",
          "rate": 0.1}]})",
       "segmentation.confusion[0].to", "unknown class"},
      {R"({"model": "noisy", "confusion": [{"from": "tree", "to": "tree",
          "rate": 0.1}]})",
       "segmentation.confusion[0].to", "same class"},
      {R"({"model": "noisy", "confusion": [{"from": "tree", "to": "rock",
          "rate": 0.7}, {"from": "tree", "to": "bush", "rate": 0.4}]})",
       "segmentation.confusion[1].rate", "add up to more than 1"},
      {R"({"model": "noisy", "confusion": [{"from": "tree", "rate": 0.1}]})",
       "segmentation.confusion[0]", "missing required key \"to\""},
      {R"({"model": "noisy", "false_blobs": -1})", "segmentation.false_blobs",
       ">= 0"},
      {R"({"model": "noisy", "missed_blobs": -0.5})",
       "segmentation.missed_blobs", ">= 0"},
      {R"({"model": "noisy", "jitter": -1})", "segmentation.jitter", ">= 0"},
      {R"({"model": "noisy", "jitter": 1.5})", "segmentation.jitter",
       "integer"},
      {R"({"model": "noisy", "blob_radius": [40, 8]})",
       "segmentation.blob_radius", "lo > hi"},
      {R"({"model": "noisy", "blob_radius": [-1, 8]})",
       "segmentation.blob_radius", ">= 0"},
      {R"({"model": "noisy", "strength": -2})", "segmentation.strength",
       ">= 0"},
      {R"({"model": "fuzzy"})", "segmentation.model", "perfect, noisy"},
      {R"({"model": "perfect", "flip": 0.1})", "segmentation.flip",
       "\"noisy\""},
      {R"({"jitter": 2})", "segmentation.jitter", "perfect model has no noise"},
  };
  for (const Case& c : cases) {
    const InputError e = ParseError(c.text);
    EXPECT_EQ(e.file(), "suite.json") << c.text;
    EXPECT_EQ(e.place(), c.place) << c.text;
    EXPECT_NE(e.problem().find(c.problem), std::string::npos)
        << c.text << ": " << e.problem();
  }
}

TEST(SegmentationParse, CommandLineSpecs) {
  const SegmentationSpec flip =
      ParseSegmentationSpec("noisy:flip=0.1", "--segmentation");
  EXPECT_EQ(flip.model, "noisy");
  EXPECT_EQ(flip.flip, 0.1);
  EXPECT_EQ(flip.jitter, 0);

  const SegmentationSpec many = ParseSegmentationSpec(
      "noisy:flip=0.05,jitter=2,blob_radius=[4,10],false_blobs=1.5,"
      "false_class=tree,strength=0.5",
      "--segmentation");
  EXPECT_EQ(many.flip, 0.05);
  EXPECT_EQ(many.jitter, 2);
  EXPECT_EQ(many.blob_radius_min, 4.0);
  EXPECT_EQ(many.blob_radius_max, 10.0);
  EXPECT_EQ(many.false_blobs, 1.5);
  EXPECT_EQ(many.false_class, kTree);
  EXPECT_EQ(many.strength, 0.5);

  EXPECT_TRUE(ParseSegmentationSpec("perfect", "--segmentation").perfect());
  const SegmentationSpec json = ParseSegmentationSpec(
      R"({"model": "noisy", "confusion": [{"from": "tree", "to": "rock",
          "rate": 0.25}]})",
      "--segmentation");
  ASSERT_EQ(json.confusion.size(), 1u);
  EXPECT_EQ(json.confusion[0].from, kTree);
  EXPECT_EQ(json.confusion[0].to, kRock);
  EXPECT_EQ(json.confusion[0].rate, 0.25);

  try {
    ParseSegmentationSpec("noisy:flip=2", "--segmentation");
    ADD_FAILURE() << "flip=2 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "--segmentation.flip");
  }
  EXPECT_THROW(ParseSegmentationSpec("noisy:flip", "--segmentation"),
               InputError);
}

TEST(SegmentationParse, DefaultsAndToJsonReadBack) {
  const SegmentationSpec defaults;
  EXPECT_EQ(defaults.false_class, kRock);
  EXPECT_EQ(defaults.blob_radius_min, 8.0);
  EXPECT_EQ(defaults.blob_radius_max, 40.0);
  EXPECT_EQ(defaults.strength, 1.0);

  SegmentationSpec spec = AllOn();
  spec.confusion.push_back({kGrass, kRoad, 0.125});
  spec.blob_radius_min = 5.0;
  spec.blob_radius_max = 12.0;
  spec.false_class = kBush;
  spec.strength = 0.75;
  for (const SegmentationSpec& s : {defaults, spec}) {
    const nlohmann::json j = ToJson(s);
    for (const char* key :
         {"model", "flip", "jitter", "false_blobs", "missed_blobs",
          "blob_radius", "false_class", "confusion", "flicker", "strength"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    const SegmentationSpec back =
        ParseSegmentation(JsonNode(j, "report.json", "segmentation"));
    EXPECT_EQ(ToJson(back), j);
  }
  EXPECT_EQ(ToJson(spec)["confusion"][1]["from"], "grass");
  EXPECT_EQ(ToJson(spec)["false_class"], "bush");
}

}  // namespace
}  // namespace povbench
