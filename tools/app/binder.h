#pragma once
// One list of fields per options struct, used three ways:
//   - Write: a default-constructed struct becomes the defaults document (so the defaults live
//     in exactly one place, the struct initialisers) and the key reference (docs table);
//   - Read: a resolved scenario document fills the struct, with type and range checks and an
//     unknown-key check on every object, each refusal naming the file and JSON pointer;
//   - Write of a parsed struct: the fully resolved scenario saved next to every result.
// A bind function looks like:
//   void bind(Binder& b, WorldOptions& o) { b.field("seed", o.seed, "layout seed"); ... }
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "app/scenario_document.h"
#include "app/scenario_reader.h"

namespace winta::app {

struct KeyDoc {
  std::string pointer, type, default_value, constraint, doc;
};

class Binder {
 public:
  enum class Mode { Read, Write };

  // Write mode: fills `node`. Read mode: reads `node` (which lives inside `doc.resolved`).
  Binder(Mode mode, nlohmann::json& node, std::string pointer, const ScenarioDocument* doc,
         std::vector<KeyDoc>* docs = nullptr);

  bool reading() const { return mode_ == Mode::Read; }
  const std::string& pointer() const { return pointer_; }

  void field(const char* key, double& v, Range range, const char* doc);
  void field(const char* key, int& v, Range range, const char* doc);
  void field(const char* key, bool& v, const char* doc);
  void field(const char* key, std::uint64_t& v, const char* doc);
  void field(const char* key, std::string& v, const std::vector<std::string>& allowed, const char* doc);
  void field(const char* key, Eigen::Vector3d& v, const char* doc);
  void field(const char* key, Eigen::Vector2d& v, const char* doc);
  void field(const char* key, std::optional<double>& v, Range range, const char* doc);  // null = unset
  // Enum-like values stored as strings.
  template <class E>
  void choice(const char* key, E& v, const std::vector<std::pair<std::string, E>>& table, const char* doc) {
    std::string s;
    std::vector<std::string> names;
    for (const auto& [n, e] : table) {
      names.push_back(n);
      if (e == v) s = n;
    }
    field(key, s, names, doc);
    if (reading())
      for (const auto& [n, e] : table)
        if (n == s) v = e;
  }
  // A required key: in read mode its absence from the user's file is an error.
  void require(const char* key);

  // Nested object.
  template <class T, class F>
  void object(const char* key, T& value, F&& bind_fn, const char* doc = "") {
    Binder child = child_binder(key, /*is_array=*/false, doc);
    bind_fn(child, value);
    child.finish();
  }
  // Array of objects; in read mode elements start from `prototype` (their defaults).
  template <class T, class F>
  void array(const char* key, std::vector<T>& items, F&& bind_fn, std::size_t min_size, const char* doc,
             const T& prototype = T{}) {
    nlohmann::json& arr = array_node(key, min_size, doc);
    if (reading()) {
      items.assign(arr.size(), prototype);
    } else {
      arr = nlohmann::json::array();
      for (std::size_t i = 0; i < items.size(); ++i) arr.push_back(nlohmann::json::object());
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      Binder child(mode_, arr[i], pointer_ + "/" + key + "/" + std::to_string(i), doc_, nullptr);
      child.expect_object();
      bind_fn(child, items[i]);
      child.finish();
    }
    if (!reading() && docs_) {
      // Document the element keys once, from the prototype.
      nlohmann::json proto_node = nlohmann::json::object();
      T proto = prototype;
      Binder pb(Mode::Write, proto_node, pointer_ + "/" + key + "/N", nullptr, docs_);
      bind_fn(pb, proto);
    }
  }
  // Free-form JSON value (validated by the caller).
  void raw(const char* key, nlohmann::json& v, const char* doc);

  // Read mode: every key of this object that no field claimed is an unknown key.
  void finish();
  [[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) const;

 private:
  Binder child_binder(const char* key, bool is_array, const char* doc);
  nlohmann::json& array_node(const char* key, std::size_t min_size, const char* doc);
  void expect_object() const;
  bool present(const char* key) const;
  void claim(const char* key);
  void add_doc(const char* key, const std::string& type, const nlohmann::json& def, const std::string& constraint,
               const char* doc);
  std::string child_pointer(const char* key) const { return pointer_ + "/" + key; }

  Mode mode_;
  nlohmann::json& node_;
  std::string pointer_;
  const ScenarioDocument* doc_;
  std::vector<KeyDoc>* docs_;
  std::vector<std::string> claimed_;
};

// The JSON a value writes to (Binder write mode): what the resolved files are made of. `bind`
// takes (Binder&, T&); the value is a copy because binding takes it by reference.
template <class T, class BindFn>
nlohmann::json bound_json(T value, BindFn bind) {
  nlohmann::json out = nlohmann::json::object();
  Binder b(Binder::Mode::Write, out, "", nullptr);
  bind(b, value);
  return out;
}

}  // namespace winta::app
