#include "world/import/sdf_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iterator>
#include <numbers>
#include <sstream>

#include "common/fixed_text.h"
#include "common/input_error.h"
#include "world/geometry/geometry.h"

namespace povbench {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A cylinder or box axis counts as vertical within about 0.08 degrees:
// worlds saved by Gazebo carry rounding noise such as "0 -0 0".
constexpr double kUprightCosine = 1.0 - 1e-6;

}  // namespace

double Round6(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // No "-0.0".
}

std::string FormatNumber(double x) {
  std::ostringstream out;
  out << std::setprecision(15) << Round6(x);
  return out.str();
}

SdfReader::SdfReader(const std::string& text, const std::string& file)
    : file_(file) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      line_starts_.push_back(i + 1);
    }
  }
}

std::string SdfReader::Position(ptrdiff_t offset) const {
  const size_t line = Line(offset);
  return "line " + std::to_string(line) + ", column " +
         std::to_string(Clamp(offset) - line_starts_[line - 1] + 1);
}

std::string SdfReader::Place(const pugi::xml_node& node) const {
  std::vector<std::string> chain;
  for (pugi::xml_node n = node;
       n && n.type() == pugi::node_element &&
       std::strcmp(n.name(), "world") != 0 && std::strcmp(n.name(), "sdf") != 0;
       n = n.parent()) {
    std::string part = n.name();
    if (const pugi::xml_attribute name = n.attribute("name")) {
      part += " '" + std::string(name.value()) + "'";
    }
    chain.push_back(std::move(part));
  }
  std::string place = "line " + std::to_string(Line(node.offset_debug()));
  if (!chain.empty()) {
    place += " (";
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      place += (it == chain.rbegin() ? "" : " > ") + *it;
    }
    place += ")";
  }
  return place;
}

void SdfReader::Fail(const pugi::xml_node& node,
                     const std::string& problem) const {
  throw InputError(file_, Place(node), problem);
}

std::vector<double> SdfReader::Numbers(const pugi::xml_node& node) const {
  std::vector<double> out;
  const std::string text = node.text().get();
  std::string_view rest = text;
  while (!(rest = Trim(rest)).empty()) {
    const size_t end = rest.find_first_of(" \t\r\n");
    const std::string_view token = rest.substr(0, end);
    double x = 0.0;
    const char* end_of_token = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end_of_token, x);
    if (ec != std::errc() || ptr != end_of_token || !std::isfinite(x)) {
      Fail(node, "\"" + std::string(token) + "\" is not a finite number");
    }
    out.push_back(x);
    rest =
        end == std::string_view::npos ? std::string_view() : rest.substr(end);
  }
  return out;
}

std::vector<double> SdfReader::ChildNumbers(
    const pugi::xml_node& parent, const char* name,
    std::vector<double> fallback) const {
  const pugi::xml_node child = parent.child(name);
  if (!child) {
    return fallback;
  }
  std::vector<double> values = Numbers(child);
  if (values.size() != fallback.size()) {
    Fail(child, "expected " + std::to_string(fallback.size()) +
                    (fallback.size() == 1 ? " number" : " numbers") +
                    ", found " + std::to_string(values.size()));
  }
  for (double v : values) {
    if (!(v > 0.0)) {
      Fail(child, "must be > 0 (got " + FormatNumber(v) + ")");
    }
  }
  return values;
}

bool SdfReader::Bool(const pugi::xml_node& node) const {
  const std::string_view value = Trim(node.text().get());
  if (value == "true" || value == "1")
    return true;
  if (value == "false" || value == "0")
    return false;
  Fail(node,
       "expected true, false, 1 or 0, found \"" + std::string(value) + "\"");
}

Isometry3d SdfReader::Pose(const pugi::xml_node& element) const {
  const pugi::xml_node pose = element.child("pose");
  if (!pose) {
    return Isometry3d::Identity();
  }
  for (const char* frame : {"frame", "relative_to"}) {
    const std::string_view value = Trim(pose.attribute(frame).value());
    if (!value.empty()) {
      Fail(pose, std::string("poses relative to a named frame (") + frame +
                     "='" + std::string(value) +
                     "') are not supported; only the parent frame");
    }
  }
  const std::string format =
      pose.attribute("rotation_format").as_string("euler_rpy");
  const std::vector<double> v = Numbers(pose);
  Isometry3d t = Isometry3d::Identity();
  if (format == "euler_rpy") {
    if (v.size() != 6) {
      Fail(pose, "expected 6 numbers (x y z roll pitch yaw), found " +
                     std::to_string(v.size()));
    }
    const double unit = pose.attribute("degrees").as_bool(false)
                            ? std::numbers::pi / 180.0
                            : 1.0;
    // SDF's Euler angles: roll about x, then pitch about y, then yaw about
    // z, all about fixed axes.
    t.linear() = (Eigen::AngleAxisd(v[5] * unit, Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(v[4] * unit, Vector3d::UnitY()) *
                  Eigen::AngleAxisd(v[3] * unit, Vector3d::UnitX()))
                     .toRotationMatrix();
  } else if (format == "quat_xyzw") {
    if (v.size() != 7) {
      Fail(pose, "expected 7 numbers (x y z qx qy qz qw), found " +
                     std::to_string(v.size()));
    }
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (q.norm() < 1e-9) {
      Fail(pose, "the quaternion is zero");
    }
    t.linear() = q.normalized().toRotationMatrix();
  } else {
    Fail(pose, "unknown rotation_format \"" + format +
                   "\" (known: euler_rpy, quat_xyzw)");
  }
  t.translation() = Vector3d(v[0], v[1], v[2]);
  return t;
}

void SdfReader::ReadModel(const pugi::xml_node& model, const Isometry3d& parent,
                          bool parent_static) {
  const Isometry3d world_model = parent * Pose(model);
  bool is_static = parent_static;
  if (const pugi::xml_node s = model.child("static")) {
    is_static = Bool(s) || parent_static;
  }
  for (const pugi::xml_node& link : model.children("link")) {
    bool link_static = is_static;
    if (const pugi::xml_node s = link.child("static")) {
      link_static = Bool(s) || is_static;
    }
    const Isometry3d world_link = world_model * Pose(link);
    for (const pugi::xml_node& collision : link.children("collision")) {
      if (!link_static) {
        ++skipped_["collision of a non-static link"];
        continue;
      }
      ReadCollision(collision, world_link * Pose(collision));
    }
  }
  for (const pugi::xml_node& nested : model.children("model")) {
    ReadModel(nested, world_model, is_static);
  }
  CountIncludes(model);
}

void SdfReader::ReadWorld(const pugi::xml_node& world) {
  for (const pugi::xml_node& model : world.children("model")) {
    ReadModel(model, Isometry3d::Identity(), false);
  }
  CountIncludes(world);
}

void SdfReader::CountIncludes(const pugi::xml_node& parent) {
  const auto includes = parent.children("include");
  if (const auto n = std::distance(includes.begin(), includes.end()); n > 0) {
    skipped_["<include> (not resolved)"] += static_cast<int>(n);
  }
}

size_t SdfReader::Clamp(ptrdiff_t offset) {
  return offset < 0 ? 0 : static_cast<size_t>(offset);
}

size_t SdfReader::Line(ptrdiff_t offset) const {
  const auto next =
      std::upper_bound(line_starts_.begin(), line_starts_.end(), Clamp(offset));
  return static_cast<size_t>(next - line_starts_.begin());
}

void SdfReader::ReadCollision(const pugi::xml_node& collision,
                              const Isometry3d& pose) {
  const pugi::xml_node geometry = collision.child("geometry");
  pugi::xml_node shape;
  for (const pugi::xml_node& child : geometry.children()) {
    if (child.type() == pugi::node_element) {
      shape = child;
      break;
    }
  }
  if (!shape) {
    Fail(collision, "a collision needs a <geometry> with a shape");
  }
  const std::string kind = shape.name();
  const Matrix3d& r = pose.linear();
  ImportedObstacle o;
  o.center = pose.translation().head<2>();
  if (kind == "cylinder") {
    if (std::abs(r(2, 2)) < kUprightCosine) {
      ++skipped_["tilted cylinder collision"];
      return;
    }
    o.is_cylinder = true;
    o.radius = ChildNumbers(shape, "radius", {1.0})[0];
    o.height = ChildNumbers(shape, "length", {1.0})[0];
  } else if (kind == "box") {
    const std::vector<double> size =
        ChildNumbers(shape, "size", {1.0, 1.0, 1.0});
    // The box stands on whichever of its axes is vertical; the other two
    // span its footprint, turned by the yaw of the first of them.
    int up = -1;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(r(2, k)) >= kUprightCosine) {
        up = k;
      }
    }
    if (up < 0) {
      ++skipped_["tilted box collision"];
      return;
    }
    const int i = (up + 1) % 3;
    const int j = (up + 2) % 3;
    o.is_cylinder = false;
    o.size = Vector2d(size[i], size[j]);
    o.yaw = WrapAngle(std::atan2(r(1, i), r(0, i)));
    o.height = size[up];
  } else {
    ++skipped_[kind + " collision"];
    return;
  }
  obstacles_.push_back(o);
}

}  // namespace povbench
