#pragma once

#include <string>

#include "common/json_node.h"
#include "world/sensors/odometry.h"
#include "world/sensors/segmentation.h"

namespace povbench {

// The segmentation model of a suite (`"segmentation": {...}`) or of the
// command line (`--segmentation SPEC`, where SPEC is `perfect`,
// `MODEL:key=value,key=value` such as `noisy:flip=0.05,blob_radius=[4,20]`,
// or a JSON object). Keys (world/segmentation.h defines the models):
// model ("perfect" or "noisy"), flip, jitter, false_blobs, missed_blobs,
// blob_radius ([lo, hi] or one number), false_class, confusion (a list of
// {"from", "to", "rate"}; JSON only), flicker, strength. Noise under
// "perfect", an unknown key or class, a probability outside [0, 1], a
// negative count or a confusion class whose rates add up to more than 1 is
// an InputError naming the JSON path. ToJson writes every field.
SegmentationSpec ParseSegmentation(const JsonNode& node);
SegmentationSpec ParseSegmentationSpec(const std::string& spec,
                                       const std::string& place);
nlohmann::json ToJson(const SegmentationSpec& spec);

// The odometry model of a suite (`"odometry": {...}`).
OdometrySpec ParseOdometry(const JsonNode& node);
nlohmann::json ToJson(const OdometrySpec& spec);

}  // namespace povbench
