#include "engine/scene/json_reader.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::scene::json {
namespace {

const char* type_name(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

}  // namespace

void Node::fail(const std::string& what) const { throw SceneError(*file_ + ": " + path_ + ": " + what); }

bool Node::has(const char* key) const { return value_->is_object() && value_->contains(key); }

Node Node::at(const char* key) const {
  expect_object();
  const auto it = value_->find(key);
  if (it == value_->end()) fail(std::string("missing required member '") + key + "'");
  return Node(*it, path_ + "." + key, *file_);
}

Node Node::at(std::size_t i) const { return Node((*value_)[i], path_ + "[" + std::to_string(i) + "]", *file_); }

std::optional<Node> Node::find(const char* key) const {
  expect_object();
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return Node(*it, path_ + "." + key, *file_);
}

void Node::expect_object() const {
  if (!value_->is_object()) fail(std::string("expected an object, got ") + type_name(*value_));
}

std::size_t Node::array_size() const {
  if (!value_->is_array()) fail(std::string("expected an array, got ") + type_name(*value_));
  return value_->size();
}

double Node::number() const {
  if (!value_->is_number()) fail(std::string("expected a number, got ") + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double Node::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) fail("expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                             std::to_string(v));
  return v;
}

uint64_t Node::count(uint64_t max) const {
  if (!value_->is_number_integer() && !value_->is_number_unsigned())
    fail(std::string("expected a non-negative integer, got ") + type_name(*value_));
  if (value_->is_number_integer() && value_->get<int64_t>() < 0) fail("expected a non-negative integer");
  const uint64_t v = value_->get<uint64_t>();
  if (v > max) fail(std::to_string(v) + " is too large; at most " + std::to_string(max) + " is allowed");
  return v;
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail(std::string("expected true or false, got ") + type_name(*value_));
  return value_->get<bool>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail(std::string("expected a string, got ") + type_name(*value_));
  return value_->get<std::string>();
}

std::vector<double> Node::numbers(std::size_t n) const {
  const auto fail_shape = [&] { fail("expected an array of " + std::to_string(n) + " numbers"); };
  if (!value_->is_array() || value_->size() != n) fail_shape();
  std::vector<double> out;
  for (const auto& v : *value_) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail_shape();
    out.push_back(v.get<double>());
  }
  return out;
}

glm::vec3 Node::vec3() const {
  const auto v = numbers(3);
  return glm::vec3(glm::dvec3(v[0], v[1], v[2]));
}

glm::vec4 Node::vec4() const {
  const auto v = numbers(4);
  return glm::vec4(glm::dvec4(v[0], v[1], v[2], v[3]));
}

void Node::only_keys(const std::vector<std::string>& known) const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it)
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      Node(it.value(), path_ + "." + it.key(), *file_).fail("unknown member (expected one of: " + list + ")");
    }
}

}  // namespace skyglass::scene::json
