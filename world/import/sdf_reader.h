#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pugixml.hpp>

#include "common/fixed_text.h"

namespace povbench {

// The SDF side of the Gazebo importer (gazebo_import.cc only): walks the
// models of a world and collects its static cylinders and boxes.

// Values in the written scenario are rounded to micrometres (and
// micro-radians), so that the translation does not leave ...0000001 tails.
double Round6(double x);
// For messages: as short as the value allows ("-2", "0.075").
std::string FormatNumber(double x);

// One collision as a vertical prism, in Gazebo's x, y.
struct ImportedObstacle {
  bool is_cylinder = true;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;                             // Cylinder.
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // Box footprint.
  double yaw = 0.0;                                // Box.
  double height = 0.0;
};

// Walks one SDF document. Holds the text only to turn the XML nodes' byte
// offsets into line numbers for messages.
class SdfReader {
 public:
  SdfReader(const std::string& text, const std::string& file);

  // "line L, column C" of a byte offset.
  std::string Position(ptrdiff_t offset) const;

  // The line of an element and its chain of elements below the world, as
  // "line 12 (model 'a' > link 'l' > pose)".
  std::string Place(const pugi::xml_node& node) const;

  [[noreturn]] void Fail(const pugi::xml_node& node,
                         const std::string& problem) const;

  std::vector<double> Numbers(const pugi::xml_node& node) const;

  // A child element's numbers (SDF's default when the element is absent).
  std::vector<double> ChildNumbers(const pugi::xml_node& parent,
                                   const char* name,
                                   std::vector<double> fallback) const;

  // SDF booleans: true/false or 1/0.
  bool Bool(const pugi::xml_node& node) const;

  // The element's <pose> relative to its parent frame (identity without
  // one): x y z roll pitch yaw (radians, or degrees with degrees="true"), or
  // x y z qx qy qz qw with rotation_format="quat_xyzw".
  Eigen::Isometry3d Pose(const pugi::xml_node& element) const;

  // A model (and the models nested in it) at `parent` in the world.
  void ReadModel(const pugi::xml_node& model, const Eigen::Isometry3d& parent,
                 bool parent_static);

  void ReadWorld(const pugi::xml_node& world);

  const std::vector<ImportedObstacle>& obstacles() const { return obstacles_; }
  const std::map<std::string, int>& skipped() const { return skipped_; }

 private:
  // <include>s name models by URI (Gazebo's model path or Fuel), which a
  // file alone cannot resolve.
  void CountIncludes(const pugi::xml_node& parent);

  static size_t Clamp(ptrdiff_t offset);

  // 1-based line of a byte offset.
  size_t Line(ptrdiff_t offset) const;

  void ReadCollision(const pugi::xml_node& collision,
                     const Eigen::Isometry3d& pose);

  std::string file_;
  std::vector<size_t> line_starts_;
  std::vector<ImportedObstacle> obstacles_;
  std::map<std::string, int> skipped_;
};

}  // namespace povbench
