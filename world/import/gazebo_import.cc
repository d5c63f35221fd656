#include "world/import/gazebo_import.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>
#include <pugixml.hpp>

#include "common/input_error.h"
#include "common/read_file.h"
#include "world/geometry/geometry.h"
#include "world/scenario/scenario.h"

namespace povbench {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A cylinder or box axis counts as vertical within about 0.08 degrees:
// worlds saved by Gazebo carry rounding noise such as "0 -0 0".
constexpr double kUprightCosine = 1.0 - 1e-6;

// A world or .npy file's bytes; a missing file (or a directory) is "no
// such file", which tells the user more than "cannot open file".
std::string ReadWholeFile(const std::string& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw InputError(file, "", "no such file");
  }
  return ReadFile(file);
}

// Values in the written scenario are rounded to micrometres (and
// micro-radians), so that the translation does not leave ...0000001 tails.
double Round6(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // No "-0.0".
}

// For messages: as short as the value allows ("-2", "0.075").
std::string FormatNumber(double x) {
  std::ostringstream out;
  out << std::setprecision(15) << Round6(x);
  return out.str();
}

std::string_view Trim(std::string_view s) {
  const auto space = [](char c) {
    return std::strchr(" \t\r\n", c) != nullptr;
  };
  while (!s.empty() && space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && space(s.back()))
    s.remove_suffix(1);
  return s;
}

// One collision as a vertical prism, in Gazebo's x, y.
struct ImportedObstacle {
  bool is_cylinder = true;
  Vector2d center = Vector2d::Zero();
  double radius = 0.0;               // Cylinder.
  Vector2d size = Vector2d::Zero();  // Box footprint.
  double yaw = 0.0;                  // Box.
  double height = 0.0;
};

// Walks one SDF document. Holds the text only to turn the XML nodes' byte
// offsets into line numbers for messages.
class SdfReader {
 public:
  SdfReader(const std::string& text, const std::string& file) : file_(file) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        line_starts_.push_back(i + 1);
      }
    }
  }

  // "line L, column C" of a byte offset.
  std::string Position(ptrdiff_t offset) const {
    const size_t line = Line(offset);
    return "line " + std::to_string(line) + ", column " +
           std::to_string(Clamp(offset) - line_starts_[line - 1] + 1);
  }

  // The line of an element and its chain of elements below the world, as
  // "line 12 (model 'a' > link 'l' > pose)".
  std::string Place(const pugi::xml_node& node) const {
    std::vector<std::string> chain;
    for (pugi::xml_node n = node; n && n.type() == pugi::node_element &&
                                  std::strcmp(n.name(), "world") != 0 &&
                                  std::strcmp(n.name(), "sdf") != 0;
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

  [[noreturn]] void Fail(const pugi::xml_node& node,
                         const std::string& problem) const {
    throw InputError(file_, Place(node), problem);
  }

  std::vector<double> Numbers(const pugi::xml_node& node) const {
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

  // A child element's numbers (SDF's default when the element is absent).
  std::vector<double> ChildNumbers(const pugi::xml_node& parent,
                                   const char* name,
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

  // SDF booleans: true/false or 1/0.
  bool Bool(const pugi::xml_node& node) const {
    const std::string_view value = Trim(node.text().get());
    if (value == "true" || value == "1")
      return true;
    if (value == "false" || value == "0")
      return false;
    Fail(node,
         "expected true, false, 1 or 0, found \"" + std::string(value) + "\"");
  }

  // The element's <pose> relative to its parent frame (identity without
  // one): x y z roll pitch yaw (radians, or degrees with degrees="true"), or
  // x y z qx qy qz qw with rotation_format="quat_xyzw".
  Isometry3d Pose(const pugi::xml_node& element) const {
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

  // A model (and the models nested in it) at `parent` in the world.
  void ReadModel(const pugi::xml_node& model, const Isometry3d& parent,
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

  void ReadWorld(const pugi::xml_node& world) {
    for (const pugi::xml_node& model : world.children("model")) {
      ReadModel(model, Isometry3d::Identity(), false);
    }
    CountIncludes(world);
  }

  const std::vector<ImportedObstacle>& obstacles() const { return obstacles_; }
  const std::map<std::string, int>& skipped() const { return skipped_; }

 private:
  // <include>s name models by URI (Gazebo's model path or Fuel), which a
  // file alone cannot resolve.
  void CountIncludes(const pugi::xml_node& parent) {
    const auto includes = parent.children("include");
    if (const auto n = std::distance(includes.begin(), includes.end()); n > 0) {
      skipped_["<include> (not resolved)"] += static_cast<int>(n);
    }
  }

  static size_t Clamp(ptrdiff_t offset) {
    return offset < 0 ? 0 : static_cast<size_t>(offset);
  }

  // 1-based line of a byte offset.
  size_t Line(ptrdiff_t offset) const {
    const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                       Clamp(offset));
    return static_cast<size_t>(next - line_starts_.begin());
  }

  void ReadCollision(const pugi::xml_node& collision, const Isometry3d& pose) {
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

  std::string file_;
  std::vector<size_t> line_starts_;
  std::vector<ImportedObstacle> obstacles_;
  std::map<std::string, int> skipped_;
};

// Points standing for an obstacle's extent, for the arena's bounds.
std::vector<Vector2d> ExtentPoints(const ImportedObstacle& o) {
  if (!o.is_cylinder) {
    return BoxCorners(o.center, o.size, o.yaw);
  }
  return {o.center - Vector2d(o.radius, o.radius),
          o.center + Vector2d(o.radius, o.radius)};
}

nlohmann::ordered_json Point(const Vector2d& p) {
  return {Round6(p.x()), Round6(p.y())};
}

}  // namespace

GazeboImport ImportGazeboWorldText(const std::string& text,
                                   const std::string& file,
                                   const GazeboImportOptions& options) {
  SdfReader reader(text, file);
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(text.data(), text.size());
  if (!parsed) {
    throw InputError(file, reader.Position(parsed.offset),
                     std::string("malformed XML: ") + parsed.description());
  }
  const pugi::xml_node sdf = document.document_element();
  if (std::strcmp(sdf.name(), "sdf") != 0) {
    throw InputError(file, reader.Place(sdf),
                     "the root element is <" + std::string(sdf.name()) +
                         ">, expected <sdf>");
  }
  const auto worlds = sdf.children("world");
  const auto world_count = std::distance(worlds.begin(), worlds.end());
  if (world_count != 1) {
    throw InputError(
        file, reader.Place(sdf),
        "expected one <world>, found " + std::to_string(world_count));
  }
  reader.ReadWorld(sdf.child("world"));
  const std::vector<ImportedObstacle>& obstacles = reader.obstacles();
  if (obstacles.empty()) {
    throw InputError(file, reader.Place(sdf.child("world")),
                     "the world has no static cylinder or box to import");
  }

  GazeboImport out;
  out.skipped = reader.skipped();
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d hi = -lo;
  auto include = [&](const Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const ImportedObstacle& o : obstacles) {
    for (const Vector2d& p : ExtentPoints(o)) {
      include(p);
    }
    (o.is_cylinder ? out.cylinders : out.boxes) += 1;
  }
  const Vector2d start(kBarnStartX, kBarnStartY);
  const Vector2d goal(kBarnGoalX, kBarnGoalY);
  if (options.barn) {
    include(start);
    include(goal);
  }
  // The arena's corner goes `margin` below the lowest extent, rounded to a
  // millimetre so that the offset reads cleanly in the description.
  // The far side is rounded up, by less than a nanometre of slack so that
  // 6.5000000000001 stays 6.5.
  const Vector2d corner =
      ((lo.array() - options.margin) * 1000.0).round() / 1000.0;
  out.offset = -corner;
  const Vector2d size =
      ((hi.array() + options.margin - corner.array()) * 1000.0 - 1e-6).ceil() /
      1000.0;

  const std::string name = options.name.empty()
                               ? std::filesystem::path(file).stem().string()
                               : options.name;
  std::string description =
      "From " + std::filesystem::path(file).filename().string() +
      " (Gazebo SDF): " + std::to_string(out.cylinders) +
      " static cylinders and " + std::to_string(out.boxes) +
      " static boxes, moved by (" + FormatNumber(out.offset.x()) + ", " +
      FormatNumber(out.offset.y()) + ") m into the arena";
  if (options.barn) {
    description += "; BARN protocol: start (" + FormatNumber(kBarnStartX) +
                   ", " + FormatNumber(kBarnStartY) + ", yaw " +
                   FormatNumber(kBarnStartYaw) + "), goal (" +
                   FormatNumber(kBarnGoalX) + ", " + FormatNumber(kBarnGoalY) +
                   ") in Gazebo coordinates, " +
                   FormatNumber(kBarnGoalTolerance) + " m goal tolerance, " +
                   FormatNumber(kBarnTimeLimit) + " s, " +
                   FormatNumber(kBarnTopSpeed) + " m/s";
  }

  nlohmann::ordered_json& s = out.scenario;
  s["schema"] = kScenarioSchema;
  s["name"] = name;
  s["description"] = description;
  s["arena"] = {{"size", Point(size)}, {"walls", true}};
  s["ground"] = {{"class", "floor"}};
  s["navigable"] = {"floor"};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ImportedObstacle& o : obstacles) {
    const Vector2d center = o.center + out.offset;
    if (o.is_cylinder) {
      list.push_back({{"shape", "circle"},
                      {"center", Point(center)},
                      {"radius", Round6(o.radius)},
                      {"height", Round6(o.height)},
                      {"class", options.cylinder_class}});
    } else {
      list.push_back({{"shape", "box"},
                      {"center", Point(center)},
                      {"size", Point(o.size)},
                      {"yaw", Round6(o.yaw)},
                      {"height", Round6(o.height)},
                      {"class", options.box_class}});
    }
  }
  s["obstacles"] = std::move(list);
  if (options.barn) {
    const Vector2d a = start + out.offset;
    s["episodes"] = {{"time_limit", kBarnTimeLimit},
                     {"goal_tolerance", kBarnGoalTolerance}};
    s["pairs"] = nlohmann::ordered_json::array(
        {{{"start", {Round6(a.x()), Round6(a.y()), kBarnStartYaw}},
          {"goal", Point(goal + out.offset)}}});
    s["robot"] = {{"footprint", {kBarnRobotLength, kBarnRobotWidth}},
                  {"v_max", kBarnTopSpeed}};
  } else {
    // Pairs drawn across the whole arena: the defaults are made for 30 m
    // arenas and may ask for more distance than the world has.
    const double diagonal = size.norm();
    s["episodes"] = {{"pairs", 20},
                     {"seed", 1},
                     {"min_distance", std::round(3.0 * diagonal) / 10.0},
                     {"max_distance", std::ceil(10.0 * diagonal) / 10.0}};
  }
  if (options.barn_reference_length_m) {
    s["barn"] = {
        {"reference_length_m", Round6(*options.barn_reference_length_m)}};
  }
  return out;
}

GazeboImport ImportGazeboWorld(const std::string& file,
                               const GazeboImportOptions& options) {
  return ImportGazeboWorldText(ReadWholeFile(file), file, options);
}

Vector2d BarnCellToGazebo(int64_t x, int64_t y) {
  // BARN's cylinders have radius 0.075 m, so cells are 0.15 m apart; the
  // shifts place the grid in the corridor (BARN's
  // path_coord_to_gazebo_coord).
  return {0.15 * static_cast<double>(x) - 4.575,
          0.15 * static_cast<double>(y) + 5.075};
}

namespace {

// The header of a .npy file is a Python dict literal such as
// {'descr': '<i8', 'fortran_order': False, 'shape': (43, 2), }.
class NpyHeaderParser {
 public:
  NpyHeaderParser(std::string_view text, const std::string& file)
      : text_(text), file_(file) {}

  void Parse(std::string* descr, bool* fortran_order,
             std::vector<size_t>* shape) {
    bool have_descr = false, have_order = false, have_shape = false;
    Expect('{');
    while (!Peek('}')) {
      const std::string key = QuotedString();
      Expect(':');
      if (key == "descr") {
        *descr = QuotedString();
        have_descr = true;
      } else if (key == "fortran_order") {
        *fortran_order = Boolean();
        have_order = true;
      } else if (key == "shape") {
        *shape = Tuple();
        have_shape = true;
      } else {
        Fail("unknown key '" + key + "'");
      }
      if (!Peek('}')) {
        Expect(',');
      }
    }
    Expect('}');
    if (!have_descr || !have_order || !have_shape) {
      Fail("needs the keys descr, fortran_order and shape");
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(file_, "header",
                     problem + " in " + std::string(Trim(text_)));
  }

  void SkipSpace() {
    while (at_ < text_.size() &&
           std::strchr(" \t\r\n", text_[at_]) != nullptr) {
      ++at_;
    }
  }

  bool Peek(char c) {
    SkipSpace();
    return at_ < text_.size() && text_[at_] == c;
  }

  void Expect(char c) {
    if (!Peek(c)) {
      Fail(std::string("expected '") + c + "'");
    }
    ++at_;
  }

  std::string QuotedString() {
    SkipSpace();
    if (at_ >= text_.size() || (text_[at_] != '\'' && text_[at_] != '"')) {
      Fail("expected a quoted string");
    }
    const char quote = text_[at_++];
    const size_t end = text_.find(quote, at_);
    if (end == std::string_view::npos) {
      Fail("unterminated string");
    }
    std::string s(text_.substr(at_, end - at_));
    at_ = end + 1;
    return s;
  }

  bool Boolean() {
    SkipSpace();
    for (const auto& [word, value] :
         {std::pair{"True", true}, std::pair{"False", false}}) {
      if (text_.substr(at_, std::strlen(word)) == word) {
        at_ += std::strlen(word);
        return value;
      }
    }
    Fail("expected True or False");
  }

  std::vector<size_t> Tuple() {
    std::vector<size_t> values;
    Expect('(');
    while (!Peek(')')) {
      size_t v = 0;
      const auto [ptr, ec] =
          std::from_chars(text_.data() + at_, text_.data() + text_.size(), v);
      if (ec != std::errc()) {
        Fail("expected a dimension");
      }
      at_ = static_cast<size_t>(ptr - text_.data());
      values.push_back(v);
      if (!Peek(')')) {
        Expect(',');
      }
    }
    Expect(')');
    return values;
  }

  std::string_view text_;
  std::string file_;
  size_t at_ = 0;
};

uint64_t LittleEndian(std::string_view bytes, size_t at, size_t width) {
  uint64_t v = 0;
  for (size_t k = 0; k < width; ++k) {
    v |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[at + k]))
         << (8 * k);
  }
  return v;
}

}  // namespace

NpyArray ParseNpy(std::string_view bytes, const std::string& file) {
  static constexpr std::string_view kMagic("\x93NUMPY", 6);
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic) {
    throw InputError(file, "magic", "not a numpy .npy file");
  }
  const int major = static_cast<unsigned char>(bytes[6]);
  size_t header_at = 10;
  size_t header_length = 0;
  if (major == 1) {
    header_length = LittleEndian(bytes, 8, 2);
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) {
      throw InputError(file, "header", "the file ends inside the header");
    }
    header_length = LittleEndian(bytes, 8, 4);
    header_at = 12;
  } else {
    throw InputError(file, "version",
                     "unsupported .npy version " + std::to_string(major) +
                         " (known: 1, 2, 3)");
  }
  if (header_length > bytes.size() - header_at) {
    throw InputError(file, "header", "the file ends inside the header");
  }
  std::string descr;
  bool fortran_order = false;
  NpyArray array;
  NpyHeaderParser(bytes.substr(header_at, header_length), file)
      .Parse(&descr, &fortran_order, &array.shape);
  if (fortran_order) {
    throw InputError(file, "header", "fortran_order True is not supported");
  }
  // descr: byte order, kind, item size; '|' (not applicable) for one byte.
  const bool sized =
      descr.size() == 3 && std::isdigit(static_cast<unsigned char>(descr[2]));
  const size_t width = sized ? static_cast<size_t>(descr[2] - '0') : 0;
  const bool known_width = width == 1 || width == 2 || width == 4 || width == 8;
  if (!known_width || (descr[1] != 'i' && descr[1] != 'u') ||
      !(descr[0] == '<' || (descr[0] == '|' && width == 1))) {
    throw InputError(file, "header",
                     "descr '" + descr +
                         "' is not supported (little-endian "
                         "integers: <i1 to <i8, <u1 to <u8)");
  }
  const bool is_signed = descr[1] == 'i';
  size_t count = 1;
  for (size_t d : array.shape) {
    if (d != 0 && count > std::numeric_limits<size_t>::max() / d) {
      throw InputError(file, "header", "the shape is too large");
    }
    count *= d;
  }
  const size_t data_at = header_at + header_length;
  const size_t available = bytes.size() - data_at;
  if (count > available / width || count * width != available) {
    throw InputError(file, "data",
                     "holds " + std::to_string(available) +
                         " bytes, the shape needs " + std::to_string(count) +
                         " values of " + std::to_string(width) + " bytes");
  }
  array.values.reserve(count);
  for (size_t k = 0; k < count; ++k) {
    const uint64_t raw = LittleEndian(bytes, data_at + k * width, width);
    int64_t value = 0;
    if (is_signed) {
      // Sign-extend from the item's width.
      const unsigned shift = static_cast<unsigned>(64 - 8 * width);
      value = static_cast<int64_t>(raw << shift) >> shift;
    } else {
      if (raw > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
        throw InputError(file, "data[" + std::to_string(k) + "]",
                         "value " + std::to_string(raw) + " is too large");
      }
      value = static_cast<int64_t>(raw);
    }
    array.values.push_back(value);
  }
  return array;
}

NpyArray ReadNpy(const std::string& file) {
  const std::string bytes = ReadWholeFile(file);
  return ParseNpy(bytes, file);
}

double BarnReferenceLength(const NpyArray& path, const std::string& file) {
  if (path.shape.size() != 2 || path.shape[1] != 2 || path.shape[0] < 1) {
    std::string shape;
    for (size_t d : path.shape) {
      shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    }
    throw InputError(
        file, "shape",
        "a BARN path is an N x 2 array of cells (N >= 1), found (" + shape +
            ")");
  }
  Vector2d previous(kBarnStartX, kBarnStartY);
  double length = 0.0;
  for (size_t i = 0; i < path.shape[0]; ++i) {
    const Vector2d p =
        BarnCellToGazebo(path.values[2 * i], path.values[2 * i + 1]);
    length += (p - previous).norm();
    previous = p;
  }
  return length + (Vector2d(kBarnGoalX, kBarnGoalY) - previous).norm();
}

}  // namespace povbench
