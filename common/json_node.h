#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/read_file.h"

namespace povbench {

// Reads a JSON file (at most `max_bytes`, common/read_file.h) into a
// document, turning a syntax error, nesting deeper than kMaxJsonDepth or a
// duplicate key (common/json_guard.h) into an InputError that names the
// file, the line and the column.
nlohmann::json ParseJsonFile(const std::string& file,
                             size_t max_bytes = kMaxInputFileBytes);
nlohmann::json ParseJsonText(const std::string& text, const std::string& file);

// A strict, path-tracking view of one value inside a JSON document: every
// accessor that finds the wrong type, a missing key or an unknown key throws
// an InputError naming the file and the JSON path (`obstacles[3].radius`).
// The view does not own the document; keep the document alive.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string path);

  const nlohmann::json& raw() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  bool Has(std::string_view key) const;
  JsonNode At(std::string_view key) const;  // The key must exist.
  JsonNode At(size_t index) const;          // Within an array.
  size_t ArraySize() const;                 // The value must be an array.
  std::vector<JsonNode> Elements() const;   // The value must be an array.

  // Fails when the object holds a key outside `allowed`.
  void ExpectOnlyKeys(std::initializer_list<std::string_view> allowed) const;
  void ExpectOnlyKeys(std::span<const std::string_view> allowed) const;
  void ExpectObject() const;

  double Number() const;
  int Int() const;
  bool Bool() const;
  std::string String() const;
  Eigen::Vector2d Vec2() const;
  // A [lo, hi] pair with lo <= hi, or a single number meaning [x, x].
  Eigen::Vector2d Range() const;
  std::vector<Eigen::Vector2d> Points() const;
  std::vector<std::string> Strings() const;

  double NumberOr(std::string_view key, double fallback) const;
  int IntOr(std::string_view key, int fallback) const;
  bool BoolOr(std::string_view key, bool fallback) const;
  std::string StringOr(std::string_view key, std::string fallback) const;

  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  std::string ChildPath(std::string_view key) const;
  std::string TypeName() const;

  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace povbench
