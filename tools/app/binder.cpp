#include "app/binder.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/scenario_error.h"

namespace winta::app {
using nlohmann::json;

namespace {
std::string range_text(const Range& r) {
  std::ostringstream s;
  s.precision(10);
  const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  if (lo && hi) s << (r.min_exclusive ? "(" : "[") << r.min << ", " << r.max << (r.max_exclusive ? ")" : "]");
  else if (lo) s << (r.min_exclusive ? "> " : ">= ") << r.min;
  else if (hi) s << "<= " << r.max;
  return s.str();
}
std::string json_type(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}
}  // namespace

Binder::Binder(Mode mode, json& node, std::string pointer, const ScenarioDocument* doc, std::vector<KeyDoc>* docs)
    : mode_(mode), node_(node), pointer_(std::move(pointer)), doc_(doc), docs_(docs) {
  if (!reading() && !node_.is_object()) node_ = json::object();
}

void Binder::fail(const std::string& key, const std::string& expected, const std::string& found) const {
  const std::string ptr = key.empty() ? pointer_ : pointer_ + "/" + key;
  throw ScenarioError(doc_ ? doc_->source_of(ptr) : std::string("<scenario>"), ptr, expected, found);
}

void Binder::expect_object() const {
  if (reading() && !node_.is_object()) fail("", "an object", json_type(node_) + " (" + node_.dump().substr(0, 50) + ")");
}

bool Binder::present(const char* key) const { return reading() && node_.is_object() && node_.contains(key); }

void Binder::claim(const char* key) { claimed_.emplace_back(key); }

void Binder::add_doc(const char* key, const std::string& type, const json& def, const std::string& constraint,
                     const char* doc) {
  if (docs_) docs_->push_back({child_pointer(key), type, def.dump(), constraint, doc});
}

void Binder::require(const char* key) {
  if (reading() && !present(key)) fail(key, "this required key", "it is missing");
}

void Binder::field(const char* key, double& v, Range range, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    add_doc(key, "number", v, range_text(range), doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).number(child_pointer(key), range);
}

void Binder::field(const char* key, std::optional<double>& v, Range range, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v ? json(*v) : json(nullptr);
    add_doc(key, "number or null", node_[key], range_text(range), doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).optional_number(child_pointer(key), range);
}

void Binder::field(const char* key, int& v, Range range, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    add_doc(key, "integer", v, range_text(range), doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).integer(child_pointer(key), range);
}

void Binder::field(const char* key, bool& v, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    add_doc(key, "boolean", v, "", doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).boolean(child_pointer(key));
}

void Binder::field(const char* key, std::uint64_t& v, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    add_doc(key, "seed (integer >= 0)", v, "", doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).seed(child_pointer(key));
}

void Binder::field(const char* key, std::string& v, const std::vector<std::string>& allowed, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    std::string c;
    for (const auto& a : allowed) c += (c.empty() ? "" : " | ") + a;
    add_doc(key, "string", v, c, doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).string(child_pointer(key), allowed);
}

void Binder::field(const char* key, Eigen::Vector3d& v, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = {v.x(), v.y(), v.z()};
    add_doc(key, "[x, y, z]", node_[key], "", doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).vec3(child_pointer(key));
}

void Binder::field(const char* key, Eigen::Vector2d& v, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = {v.x(), v.y()};
    add_doc(key, "[x, y]", node_[key], "", doc);
    return;
  }
  if (!present(key)) return;
  if (doc_) v = ScenarioReader(*doc_).vec2(child_pointer(key));
}

void Binder::raw(const char* key, json& v, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = v;
    add_doc(key, "JSON", v, "", doc);
    return;
  }
  if (present(key)) v = node_[key];
}

Binder Binder::child_binder(const char* key, bool /*is_array*/, const char* doc) {
  claim(key);
  if (!reading()) {
    node_[key] = json::object();
    if (docs_ && doc && *doc) docs_->push_back({child_pointer(key), "object", "", "", doc});
    return Binder(mode_, node_[key], child_pointer(key), doc_, docs_);
  }
  if (!node_.contains(key)) node_[key] = json::object();  // absent object: all defaults
  Binder child(mode_, node_[key], child_pointer(key), doc_, docs_);
  child.expect_object();
  return child;
}

json& Binder::array_node(const char* key, std::size_t min_size, const char* doc) {
  claim(key);
  if (!reading()) {
    if (docs_) docs_->push_back({child_pointer(key), "array", "", min_size ? ">= " + std::to_string(min_size) + " elements" : "", doc});
    return node_[key];
  }
  if (!node_.contains(key)) node_[key] = json::array();
  json& arr = node_[key];
  if (!arr.is_array()) fail(key, "an array", json_type(arr) + " (" + arr.dump().substr(0, 50) + ")");
  if (arr.size() < min_size)
    fail(key, "an array of at least " + std::to_string(min_size) + " elements", std::to_string(arr.size()) + " elements");
  return arr;
}

void Binder::finish() {
  if (!reading() || !node_.is_object()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (std::find(claimed_.begin(), claimed_.end(), it.key()) != claimed_.end()) continue;
    std::string known;
    for (const auto& c : claimed_) known += (known.empty() ? "" : ", ") + c;
    fail(it.key(), "a known key (one of: " + known + ")", "unknown key \"" + it.key() + "\"");
  }
}

}  // namespace winta::app
