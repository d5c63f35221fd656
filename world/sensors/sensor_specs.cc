#include "world/sensors/sensor_specs.h"

#include <array>
#include <vector>

#include "common/input_error.h"
#include "world/scenario/scenario.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

namespace {

double ReadProbability(const JsonNode& node) {
  const double x = node.Number();
  if (!(x >= 0.0 && x <= 1.0)) {
    node.Fail("must be in [0, 1]");
  }
  return x;
}

double ReadNonNegative(const JsonNode& node) {
  const double x = node.Number();
  if (x < 0.0) {
    node.Fail("must be >= 0");
  }
  return x;
}

// Splits `a=1,b=[2,3]` at the commas outside brackets and braces, so that
// list values such as blob_radius survive the command line.
std::vector<std::string> SplitItems(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    if (c == ',' && depth == 0) {
      items.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  if (!item.empty()) {  // As getline: no empty item after a last comma.
    items.push_back(item);
  }
  return items;
}

}  // namespace

namespace {

// The `confusion` list: class pairs whose rates from one class add up to
// at most 1.
std::vector<ClassConfusion> ReadConfusion(const JsonNode& node) {
  std::vector<ClassConfusion> confusion;
  std::array<double, 256> sum{};
  for (const JsonNode& e : node.Elements()) {
    e.ExpectOnlyKeys({"from", "to", "rate"});
    ClassConfusion c;
    c.from = ReadClassId(e.At("from"));
    c.to = ReadClassId(e.At("to"));
    if (c.to == c.from) {
      e.At("to").Fail("is the same class as \"from\"");
    }
    c.rate = ReadProbability(e.At("rate"));
    // Rates that add up to 1 in decimal may exceed it by rounding.
    sum[c.from] += c.rate;
    if (sum[c.from] > 1.0 + 1e-9) {
      e.At("rate").Fail("the confusion rates from \"" + e.At("from").String() +
                        "\" add up to more than 1");
    }
    confusion.push_back(c);
  }
  return confusion;
}

// Noise under "perfect" would be silently ignored; say so instead.
void ExpectNoNoiseIfPerfect(const JsonNode& node,
                            const SegmentationSpec& spec) {
  if (!spec.perfect()) {
    return;
  }
  // Off values are fine, so that ToJson's echo reads back.
  const char* noisy_key = spec.flip != 0.0           ? "flip"
                          : spec.jitter != 0         ? "jitter"
                          : spec.false_blobs != 0.0  ? "false_blobs"
                          : spec.missed_blobs != 0.0 ? "missed_blobs"
                          : !spec.confusion.empty()  ? "confusion"
                          : spec.flicker != 0.0      ? "flicker"
                                                     : nullptr;
  if (noisy_key != nullptr) {
    node.At(noisy_key).Fail(
        "the perfect model has no noise (use \"model\": \"noisy\")");
  }
}

}  // namespace

SegmentationSpec ParseSegmentation(const JsonNode& node) {
  node.ExpectOnlyKeys({"model", "flip", "jitter", "false_blobs", "missed_blobs",
                       "blob_radius", "false_class", "confusion", "flicker",
                       "strength"});
  SegmentationSpec spec;
  spec.model = node.StringOr("model", "perfect");
  if (spec.model != "perfect" && spec.model != "noisy") {
    node.At("model").Fail("unknown segmentation model \"" + spec.model +
                          "\" (known: perfect, noisy)");
  }
  if (node.Has("flip")) {
    spec.flip = ReadProbability(node.At("flip"));
  }
  if (node.Has("jitter")) {
    const JsonNode v = node.At("jitter");
    spec.jitter = v.Int();
    if (spec.jitter < 0) {
      v.Fail("must be >= 0");
    }
  }
  if (node.Has("false_blobs")) {
    spec.false_blobs = ReadNonNegative(node.At("false_blobs"));
  }
  if (node.Has("missed_blobs")) {
    spec.missed_blobs = ReadNonNegative(node.At("missed_blobs"));
  }
  if (node.Has("blob_radius")) {
    const JsonNode v = node.At("blob_radius");
    const Eigen::Vector2d r = v.Range();
    if (r.x() < 0.0) {
      v.Fail("blob radii must be >= 0");
    }
    spec.blob_radius_min = r.x();
    spec.blob_radius_max = r.y();
  }
  if (node.Has("false_class")) {
    spec.false_class = ReadClassId(node.At("false_class"));
  }
  if (node.Has("confusion")) {
    spec.confusion = ReadConfusion(node.At("confusion"));
  }
  if (node.Has("flicker")) {
    spec.flicker = ReadProbability(node.At("flicker"));
  }
  if (node.Has("strength")) {
    spec.strength = ReadNonNegative(node.At("strength"));
  }
  ExpectNoNoiseIfPerfect(node, spec);
  return spec;
}

SegmentationSpec ParseSegmentationSpec(const std::string& text,
                                       const std::string& place) {
  nlohmann::json j;
  if (!text.empty() && text.front() == '{') {
    j = ParseJsonText(text, place);
  } else {
    // MODEL[:key=value,...]
    const size_t colon = text.find(':');
    j["model"] = text.substr(0, colon);
    if (colon != std::string::npos) {
      for (const std::string& item : SplitItems(text.substr(colon + 1))) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos) {
          throw InputError("povbench run", place,
                           "expected key=value in \"" + item + "\"");
        }
        const std::string value = item.substr(eq + 1);
        try {
          j[item.substr(0, eq)] = nlohmann::json::parse(value);
        } catch (const nlohmann::json::parse_error&) {
          j[item.substr(0, eq)] = value;
        }
      }
    }
  }
  return ParseSegmentation(JsonNode(j, "povbench run", place));
}

nlohmann::json ToJson(const SegmentationSpec& spec) {
  nlohmann::json confusion = nlohmann::json::array();
  for (const ClassConfusion& c : spec.confusion) {
    confusion.push_back({{"from", std::string(ClassById(c.from).name)},
                         {"to", std::string(ClassById(c.to).name)},
                         {"rate", c.rate}});
  }
  return {{"model", spec.model},
          {"flip", spec.flip},
          {"jitter", spec.jitter},
          {"false_blobs", spec.false_blobs},
          {"missed_blobs", spec.missed_blobs},
          {"blob_radius",
           nlohmann::json::array({spec.blob_radius_min, spec.blob_radius_max})},
          {"false_class", std::string(ClassById(spec.false_class).name)},
          {"confusion", confusion},
          {"flicker", spec.flicker},
          {"strength", spec.strength}};
}

OdometrySpec ParseOdometry(const JsonNode& node) {
  node.ExpectOnlyKeys({"goal_offset_sigma", "drift_per_metre",
                       "yaw_drift_per_radian", "yaw_drift_per_metre"});
  OdometrySpec spec;
  auto read = [&](const char* key, double* out) {
    if (node.Has(key)) {
      const JsonNode v = node.At(key);
      *out = v.Number();
      if (*out < 0.0) {
        v.Fail("must be >= 0");
      }
    }
  };
  read("goal_offset_sigma", &spec.goal_offset_sigma);
  read("drift_per_metre", &spec.drift_per_metre);
  read("yaw_drift_per_radian", &spec.yaw_drift_per_radian);
  read("yaw_drift_per_metre", &spec.yaw_drift_per_metre);
  return spec;
}

nlohmann::json ToJson(const OdometrySpec& spec) {
  return {{"goal_offset_sigma", spec.goal_offset_sigma},
          {"drift_per_metre", spec.drift_per_metre},
          {"yaw_drift_per_radian", spec.yaw_drift_per_radian},
          {"yaw_drift_per_metre", spec.yaw_drift_per_metre}};
}

}  // namespace povbench
