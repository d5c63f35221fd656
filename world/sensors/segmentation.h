#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/random.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

// The segmentation model Gamma (the paper's segmenter): what an off-the-shelf
// segmenter would make of the rendered labels. `perfect` passes them on;
// `noisy` applies the error models below whose strength is not 0. Every
// strength defaults to 0 (off). Navigability is the scenario's.
//
// The noisy stages run in this order, each on the output of the one before
// ("present in the frame" means present in that stage's input): whole
// classes and regions, then boundaries, then single pixels, since
// per-pixel errors that were then jittered would grow into blobs.
//
//  1. flicker (probability f per frame): with probability f, one obstacle
//     class vanishes for the frame: one class drawn uniformly among those
//     present that are not navigable, not sky and not the ground class has
//     all its pixels repainted with the ground class (nothing happens when
//     there is none). One draw a frame, and one more when it fires.
//  2. missed_blobs (expected count per frame): Poisson(missed_blobs) discs,
//     each repainting its pixels that are neither navigable nor sky with
//     the ground class (an obstacle the segmenter did not see).
//  3. false_blobs (expected count per frame): Poisson(false_blobs) discs,
//     each painting `false_class` (default rock) onto its navigable pixels
//     (a phantom obstacle). With a scenario that counts false_class as
//     navigable the blobs change the labels but not the mask; likewise a
//     missed blob when the ground class is not navigable.
//     A disc (stages 2 and 3) has its centre uniform over the image (a
//     continuous point in [0, width) x [0, height)) and its radius uniform
//     in `blob_radius` [r_min, r_max] pixels; it covers the pixels whose
//     centre (u + 0.5, v + 0.5) lies within the radius, so a disc clear of
//     the edges covers about pi r^2 pixels. Each blob draws centre x,
//     centre y, radius, in that order.
//  4. jitter (integer pixels j): boundary jitter. Each pixel takes the
//     label of the pixel displaced from it by (dx, dy), each uniform in
//     [-j, j], clamped to the image; every pixel reads the stage's input,
//     not pixels already jittered. A pixel whose clamped (2j + 1)^2 window
//     holds only its own label cannot change, so displacements are drawn
//     per pixel but only for the others (those within j of a label
//     boundary), in raster order: one 64-bit draw each, dx from its low and
//     dy from its high 32 bits by multiply-shift.
//  5. confusion (a list of {from, to, rate}): each pixel of class `from`
//     becomes `to` with probability `rate`. Entries may share a `from`
//     (their rates adding up to at most 1): the pixel then becomes the `to`
//     of entry k with probability rate_k, or stays. Each pixel is visited
//     once, so confusions do not chain (a tree turned rock is not then
//     turned bush). Drawn by geometric skipping over each class's pixels.
//  6. flip (probability p): each pixel independently, with probability p,
//     takes a label drawn uniformly from the other classes present in the
//     frame; a frame of a single class is left as it is. Drawn by geometric
//     skipping: one 64-bit draw per flipped pixel, whose high 32 bits give
//     the gap since the last flipped pixel and low 32 bits the new class.
//
// `strength` s (default 1) scales the whole model so that one parameter can
// be swept: the model applied has flip min(1, s p), jitter round(s j) (at
// most 2^20), blob counts s lambda, flicker min(1, s f) and each confusion
// rate min(1, s rate) (when a class's scaled rates add up to more than 1,
// they are scaled down to add up to 1). Radii and classes are not scaled.
// Strength 0 is the perfect model.
//
// Cost on a 640 x 480 frame: a copy, then per enabled stage one pass over
// the pixels or less (long runs of one label are skipped eight bytes at a
// time), the blobs' areas, and draws for the changed pixels (for jitter,
// the boundary pixels).
struct ClassConfusion {
  uint8_t from = 0;
  uint8_t to = 0;
  double rate = 0.0;  // In [0, 1].
};

struct SegmentationSpec {
  std::string model = "perfect";  // "perfect" or "noisy".
  double flip = 0.0;              // Per-pixel probability, in [0, 1].
  int jitter = 0;                 // Pixels, >= 0.
  double false_blobs = 0.0;       // Expected blobs per frame, >= 0.
  double missed_blobs = 0.0;      // Expected blobs per frame, >= 0.
  double blob_radius_min = 8.0;   // Pixels, 0 <= min <= max.
  double blob_radius_max = 40.0;
  uint8_t false_class = 12;  // rock
  std::vector<ClassConfusion> confusion;
  double flicker = 0.0;   // Per-frame probability, in [0, 1].
  double strength = 1.0;  // >= 0.

  bool perfect() const { return model == "perfect"; }
};

// Applies the model to one frame's labels (CV_8U class ids), drawing from
// the episode's stream; a model draws only for its enabled stages, so the
// perfect model draws nothing. Navigability is the scenario's (after any
// per-run override). Not thread-safe: each episode has its own.
class SegmentationModel {
 public:
  // Throws std::invalid_argument for a spec outside the ranges above.
  SegmentationModel(const SegmentationSpec& spec,
                    const NavigableTable& navigable, uint8_t ground_class);

  // Returns the labels the planner sees: the input itself (no copy) when
  // the model changes nothing, else an image owned by the model that the
  // next call overwrites.
  const cv::Mat& Apply(const cv::Mat& labels, Rng* rng);

  // True when Apply returns its input untouched.
  bool identity() const { return identity_; }

 private:
  // One `from` class's confusions: the targets and the cumulative rates.
  struct ConfusionRow {
    double total = 0.0;
    double gap_scale = 0.0;  // Of geometric gaps at rate `total`.
    std::vector<uint8_t> to;
    std::vector<double> cumulative;
  };

  void Flicker(Rng* rng);
  void PaintBlobs(double expected, bool missed, Rng* rng);
  void Jitter(Rng* rng);
  void MarkUniformRow(const uint8_t* row, uint8_t* mark) const;
  void JitterRow(int r, Rng* rng);
  void Confuse(Rng* rng);
  void Flip(Rng* rng);
  // The classes present in out_, in increasing id order.
  const std::vector<uint8_t>& PresentClasses();

  NavigableTable navigable_;
  uint8_t ground_class_;
  uint8_t false_class_;
  double radius_min_;
  double radius_max_;
  // The effective (strength-scaled) model.
  double flip_ = 0.0;
  double flip_gap_scale_ = 0.0;
  int jitter_ = 0;
  double false_blobs_ = 0.0;
  double missed_blobs_ = 0.0;
  double flicker_ = 0.0;
  std::vector<uint8_t> confused_classes_;  // Increasing ids.
  std::vector<ConfusionRow> confusion_;    // Index = class id (256).
  bool identity_ = true;

  // Reused between frames.
  cv::Mat out_;
  cv::Mat source_;  // Jitter's input.
  std::vector<uint8_t> present_;
  std::vector<int> run_start_;
  std::vector<uint8_t> row_uniform_;
  std::vector<uint8_t> may_change_;
};

}  // namespace povbench
