// Private to skyglass_scene: typed reads from an nlohmann::json document
// that report errors with the JSON path of the offending value, e.g.
//   scene.json: $.instances[3].transform.scale: expected an array of 3 numbers
#pragma once

#include "engine/scene/scene.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::scene::json {

/// A value of the document together with its path.
class Node {
 public:
  Node(const nlohmann::json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }

  /// Throws SceneError "<file>: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

  bool has(const char* key) const;
  /// Member `key` (must exist; the node must be an object).
  Node at(const char* key) const;
  /// Element i of an array node.
  Node at(std::size_t i) const;
  std::optional<Node> find(const char* key) const;

  // Typed reads of this node; each fails with "expected ..." naming the type.
  void expect_object() const;
  std::size_t array_size() const;  ///< fails unless an array
  double number() const;           ///< finite
  double number_in(double lo, double hi) const;
  uint64_t count(uint64_t max) const;  ///< a non-negative integer <= max
  bool boolean() const;
  std::string string() const;
  glm::vec3 vec3() const;
  glm::vec4 vec4() const;
  std::vector<double> numbers(std::size_t n) const;

  /// Fails on members not in `known` (typos must not pass silently).
  void only_keys(const std::vector<std::string>& known) const;

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* file_;
};

}  // namespace skyglass::scene::json
