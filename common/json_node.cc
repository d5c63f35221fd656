#include "common/json_node.h"

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/json_guard.h"
#include "common/read_file.h"

namespace povbench {
namespace {

// Line and column (both from 1) of a byte offset, for parse errors.
std::string LineColumn(const std::string& text, size_t byte) {
  size_t line = 1;
  size_t column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

nlohmann::json ParseJsonText(const std::string& text, const std::string& file) {
  if (const auto problem = FindJsonStructureProblem(text)) {
    throw InputError(file, LineColumn(text, problem->byte), problem->problem);
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at
    // line L, column C: syntax error ..."; keep the part after the prefix.
    std::string message = e.what();
    const size_t colon = message.find("parse error");
    if (colon != std::string::npos) {
      message = message.substr(colon);
    }
    throw InputError(file, LineColumn(text, e.byte == 0 ? 0 : e.byte - 1),
                     "malformed JSON (" + message + ")");
  } catch (const nlohmann::json::exception& e) {
    // Out-of-range numbers ("1e400") and the like, found by fuzzing.
    std::string message = e.what();
    const size_t bracket = message.find("] ");
    if (bracket != std::string::npos) {
      message = message.substr(bracket + 2);
    }
    throw InputError(file, "", "malformed JSON (" + message + ")");
  }
}

nlohmann::json ParseJsonFile(const std::string& file, size_t max_bytes) {
  return ParseJsonText(ReadFile(file, max_bytes), file);
}

JsonNode::JsonNode(const nlohmann::json& value, std::string file,
                   std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

std::string JsonNode::ChildPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string JsonNode::TypeName() const {
  return value_->type_name();
}

void JsonNode::Fail(const std::string& problem) const {
  throw InputError(file_, path_.empty() ? "(top level)" : path_, problem);
}

void JsonNode::ExpectObject() const {
  if (!value_->is_object()) {
    Fail("expected an object, found " + TypeName());
  }
}

bool JsonNode::Has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::At(std::string_view key) const {
  ExpectObject();
  auto it = value_->find(key);
  if (it == value_->end()) {
    Fail("missing required key \"" + std::string(key) + "\"");
  }
  return JsonNode(*it, file_, ChildPath(key));
}

JsonNode JsonNode::At(size_t index) const {
  if (!value_->is_array()) {
    Fail("expected an array, found " + TypeName());
  }
  if (index >= value_->size()) {
    Fail("index " + std::to_string(index) + " is out of range");
  }
  return JsonNode((*value_)[index], file_,
                  path_ + "[" + std::to_string(index) + "]");
}

size_t JsonNode::ArraySize() const {
  if (!value_->is_array()) {
    Fail("expected an array, found " + TypeName());
  }
  return value_->size();
}

std::vector<JsonNode> JsonNode::Elements() const {
  std::vector<JsonNode> out;
  const size_t n = ArraySize();
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    out.push_back(At(i));
  }
  return out;
}

void JsonNode::ExpectOnlyKeys(
    std::initializer_list<std::string_view> allowed) const {
  ExpectOnlyKeys(
      std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void JsonNode::ExpectOnlyKeys(std::span<const std::string_view> allowed) const {
  ExpectObject();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (std::string_view name : allowed) {
      if (it.key() == name) {
        known = true;
        break;
      }
    }
    if (!known) {
      std::string choices;
      for (std::string_view name : allowed) {
        choices += (choices.empty() ? "" : ", ") + std::string(name);
      }
      JsonNode(*it, file_, ChildPath(it.key()))
          .Fail("unknown key \"" + it.key() + "\" (known: " + choices + ")");
    }
  }
}

double JsonNode::Number() const {
  if (!value_->is_number()) {
    Fail("expected a number, found " + TypeName());
  }
  const double x = value_->get<double>();
  if (!std::isfinite(x)) {
    Fail("expected a finite number");
  }
  return x;
}

int JsonNode::Int() const {
  if (!value_->is_number()) {
    Fail("expected an integer, found " + TypeName());
  }
  const double x = value_->get<double>();
  if (x != std::floor(x) || std::abs(x) > std::numeric_limits<int>::max()) {
    Fail("expected an integer, found " + value_->dump());
  }
  return static_cast<int>(x);
}

bool JsonNode::Bool() const {
  if (!value_->is_boolean()) {
    Fail("expected true or false, found " + TypeName());
  }
  return value_->get<bool>();
}

std::string JsonNode::String() const {
  if (!value_->is_string()) {
    Fail("expected a string, found " + TypeName());
  }
  return value_->get<std::string>();
}

Eigen::Vector2d JsonNode::Vec2() const {
  if (!value_->is_array() || value_->size() != 2) {
    Fail("expected a pair [x, y], found " + value_->dump());
  }
  return {At(size_t{0}).Number(), At(size_t{1}).Number()};
}

Eigen::Vector2d JsonNode::Range() const {
  if (value_->is_number()) {
    const double x = Number();
    return {x, x};
  }
  const Eigen::Vector2d r = Vec2();
  if (r.x() > r.y()) {
    Fail("range [lo, hi] has lo > hi");
  }
  return r;
}

std::vector<Eigen::Vector2d> JsonNode::Points() const {
  std::vector<Eigen::Vector2d> out;
  for (const JsonNode& e : Elements()) {
    out.push_back(e.Vec2());
  }
  return out;
}

std::vector<std::string> JsonNode::Strings() const {
  std::vector<std::string> out;
  for (const JsonNode& e : Elements()) {
    out.push_back(e.String());
  }
  return out;
}

double JsonNode::NumberOr(std::string_view key, double fallback) const {
  return Has(key) ? At(key).Number() : fallback;
}

int JsonNode::IntOr(std::string_view key, int fallback) const {
  return Has(key) ? At(key).Int() : fallback;
}

bool JsonNode::BoolOr(std::string_view key, bool fallback) const {
  return Has(key) ? At(key).Bool() : fallback;
}

std::string JsonNode::StringOr(std::string_view key,
                               std::string fallback) const {
  return Has(key) ? At(key).String() : fallback;
}

}  // namespace povbench
