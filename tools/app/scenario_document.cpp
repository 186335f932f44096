#include "app/scenario_document.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/scenario_error.h"

namespace winta::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string type_name_of(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string describe(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return type_name_of(v) + " (" + s + ")";
}

std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Line and column of a byte offset, for syntax errors.
std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// Records, for every leaf of `v` under `pointer`, that `file` set it.
void record_provenance(const json& v, const std::string& pointer, const std::string& file,
                       std::map<std::string, std::string>& prov) {
  prov[pointer] = file;
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      record_provenance(it.value(), pointer + "/" + escape_token(it.key()), file, prov);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) record_provenance(v[i], pointer + "/" + std::to_string(i), file, prov);
  }
}

// Child over parent: objects merge key by key, everything else replaces.
void deep_merge(json& base, const json& over) {
  if (!base.is_object() || !over.is_object()) {
    base = over;
    return;
  }
  for (auto it = over.begin(); it != over.end(); ++it) {
    if (base.contains(it.key())) deep_merge(base[it.key()], it.value());
    else base[it.key()] = it.value();
  }
}

void reject_non_finite(const json& v, const std::string& pointer, const ScenarioDocument& doc) {
  if (v.is_number_float() && !std::isfinite(v.get<double>()))
    throw ScenarioError(doc.source_of(pointer), pointer, "a finite number", v.dump());
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) reject_non_finite(it.value(), pointer + "/" + escape_token(it.key()), doc);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) reject_non_finite(v[i], pointer + "/" + std::to_string(i), doc);
  }
}

// Loads `path` and its extends chain into `out` (parents first). `stack` detects cycles.
void load_chain(const fs::path& path, std::vector<std::string>& stack, json& merged,
                std::map<std::string, std::string>& prov, const std::string& referrer) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  const std::string key = canonical.string();
  for (const auto& s : stack) {
    if (s == key) {
      std::string chain;
      for (const auto& c : stack) chain += c + " -> ";
      throw ScenarioError(referrer, "/extends", "an acyclic extends chain", "a cycle: " + chain + key);
    }
  }
  if (!fs::exists(path)) {
    if (referrer.empty()) throw ScenarioError(path.string(), "", "an existing scenario file", "no such file");
    throw ScenarioError(referrer, "/extends", "an existing parent file", "\"" + path.string() + "\" does not exist");
  }
  json doc = read_json_file(path.string());
  if (!doc.is_object()) throw ScenarioError(path.string(), "", "a JSON object at the top level", type_name_of(doc));
  stack.push_back(key);
  if (doc.contains("extends")) {
    const json& ext = doc["extends"];
    if (!ext.is_string() || ext.get<std::string>().empty())
      throw ScenarioError(path.string(), "/extends", "a relative file path (string)", describe(ext));
    const fs::path parent = path.parent_path() / ext.get<std::string>();
    load_chain(parent, stack, merged, prov, path.string());
    doc.erase("extends");
  }
  stack.pop_back();
  record_provenance(doc, "", path.string(), prov);
  deep_merge(merged, doc);
}

void apply_one(json& doc, const SetOverride& o, std::map<std::string, std::string>& prov) {
  json::json_pointer ptr;
  try {
    ptr = json::json_pointer(o.pointer);
  } catch (const json::exception&) {
    throw ScenarioError("--set " + o.text, o.pointer, "a valid key path", o.pointer);
  }
  // An array index may address an existing element or append one (index == size); a larger
  // index would silently create null elements that later errors would blame on the file.
  {
    const json* node = &doc;
    std::string walked;
    std::size_t start = 1;
    while (start <= o.pointer.size() && node) {
      const std::size_t end = std::min(o.pointer.find('/', start), o.pointer.size());
      const std::string token = o.pointer.substr(start, end - start);
      walked += "/" + token;
      if (node->is_array()) {
        const bool numeric = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
        if (!numeric || std::stoull(token) > node->size())
          throw ScenarioError("--set " + o.text, walked,
                              "an index of an existing element or " + std::to_string(node->size()) + " to append",
                              "\"" + token + "\"");
        node = std::stoull(token) < node->size() ? &(*node)[std::stoull(token)] : nullptr;
      } else if (node->is_object()) {
        node = node->contains(token) ? &(*node)[token] : nullptr;
      } else {
        node = nullptr;
      }
      start = end + 1;
    }
    // An index into an array the document does not hold would create null elements before it
    // (e.g. calibration_error.lidar_rpy_deg.2 without the array): the whole array must come first.
    for (std::size_t pos = start; !node && pos <= o.pointer.size();) {
      const std::size_t end = std::min(o.pointer.find('/', pos), o.pointer.size());
      const std::string token = o.pointer.substr(pos, end - pos);
      if (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos)
        throw ScenarioError("--set " + o.text, o.pointer.substr(0, pos - 1),
                            "an array the scenario holds before one element is set (give the whole array, e.g. key=[x, y, z])",
                            "no array");
      pos = end + 1;
    }
  }
  // Containers the override creates belong to the override too (errors inside them name it).
  std::vector<std::string> created;
  for (std::size_t cut = o.pointer.find('/', 1); cut != std::string::npos; cut = o.pointer.find('/', cut + 1)) {
    const std::string prefix = o.pointer.substr(0, cut);
    if (!doc.contains(json::json_pointer(prefix))) created.push_back(prefix);
  }
  for (const auto& c : created) prov[c] = "--set " + o.text;
  try {
    doc[ptr] = o.value;
  } catch (const json::exception& e) {
    throw ScenarioError("--set " + o.text, o.pointer, "a key path into the scenario", e.what());
  }
  record_provenance(o.value, o.pointer, "--set " + o.text, prov);
}

ScenarioDocument finish(ScenarioDocument doc) {
  reject_non_finite(doc.resolved, "", doc);
  return doc;
}

}  // namespace

SetOverride parse_set_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set " + arg, "", "key=value (e.g. gnss.rate_hz=5)", "\"" + arg + "\"");
  SetOverride o;
  o.text = arg;
  std::string path = arg.substr(0, eq);
  const std::string value = arg.substr(eq + 1);
  if (path.front() != '/') {
    std::string p = "/";
    for (char c : path) p += (c == '.') ? '/' : c;
    path = p;
  }
  o.pointer = path;
  try {
    o.value = json::parse(value);
  } catch (const json::exception&) {
    o.value = value;  // not a JSON literal: a plain string
  }
  return o;
}

std::string ScenarioDocument::source_of(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    const auto it = provenance.find(p);
    if (it != provenance.end()) return it->second;
    if (p.empty()) return file;
    p = p.substr(0, p.rfind('/'));
  }
}

json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "a readable file", "it cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  try {
    return json::parse(text);
  } catch (const json::out_of_range& e) {
    // nlohmann reports numbers beyond double range (1e999) this way; find the token for a line.
    const std::string msg = e.what();
    const auto q1 = msg.find('\''), q2 = msg.rfind('\'');
    const std::string token = (q1 != std::string::npos && q2 > q1) ? msg.substr(q1 + 1, q2 - q1 - 1) : "";
    const std::size_t at = token.empty() ? std::string::npos : text.find(token);
    throw ScenarioError(path, "", "numbers within double range",
                        "\"" + token + "\"" + (at == std::string::npos ? "" : " at " + line_col(text, at)));
  } catch (const json::parse_error& e) {
    throw ScenarioError(path, "", "valid JSON", "a syntax error at " + line_col(text, e.byte > 0 ? e.byte - 1 : 0) + " (" +
                                                    std::string(e.what()).substr(std::string(e.what()).find(':') + 2) + ")");
  }
}

void merge_over(json& base, const json& over) { deep_merge(base, over); }

ScenarioDocument load_scenario_document(const std::string& path, const std::vector<SetOverride>& overrides) {
  ScenarioDocument doc;
  doc.file = path;
  doc.resolved = json::object();
  std::vector<std::string> stack;
  load_chain(fs::path(path), stack, doc.resolved, doc.provenance, "");
  for (const auto& o : overrides) apply_one(doc.resolved, o, doc.provenance);
  return finish(std::move(doc));
}

ScenarioDocument apply_overrides(const ScenarioDocument& base, const std::vector<SetOverride>& overrides) {
  ScenarioDocument doc = base;
  for (const auto& o : overrides) apply_one(doc.resolved, o, doc.provenance);
  return finish(std::move(doc));
}

}  // namespace winta::app
