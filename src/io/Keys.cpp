// The key table read out (io/Keys.hpp): lookups, the reference's markdown tables and the JSON
// Schema; the rows themselves are io/KeyTable.cpp.
#include "io/Keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace moorfarm::io::keys {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

namespace {

bool named(const std::string& path) { return path.size() > 5 && path.compare(path.size() - 5, 5, ".NAME") == 0; }
/// A list of objects: "failures[]".
bool listed(const std::string& path) { return path.size() > 2 && path.compare(path.size() - 2, 2, "[]") == 0; }

/// The top-level key a section sits under: "line_types" for "line_types.NAME", "failures" for
/// "failures[]".
std::string topOf(const std::string& path) {
  return named(path) ? path.substr(0, path.size() - 5) : listed(path) ? path.substr(0, path.size() - 2) : path;
}

std::string json(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string Key::allowedText() const {
  if (!allowed.empty()) return allowed;
  // What the type alone says, for the types whose values are not bounded numbers or choices.
  static const std::map<Type, const char*> by_type = {
      {Type::Text, "a name"}, {Type::Matrix6, "6 numbers (a diagonal) or 6 rows of 6"}, {Type::Vector2, "[x, y]"},
      {Type::NameOrList, "a name, or a list of names"}, {Type::Map, "map"}, {Type::List, "list"},
      {Type::Objects, "map name -> object"}, {Type::Boolean, "true, false"}};
  if (const auto it = by_type.find(type); it != by_type.end()) return it->second;
  if (type == Type::Choice) {
    std::string s;
    for (const std::string& c : choices) s += (s.empty() ? "" : ", ") + c;
    return s;
  }
  if (type == Type::Vector3 || type == Type::Vector6) {
    Key each = *this;
    each.type = Type::Number;
    const std::string bound = each.allowedText();
    return std::string(type == Type::Vector3 ? "[x, y, z]" : "6 numbers") + (bound == "any" ? "" : ", each " + bound);
  }
  if (type == Type::NumberOrTable) {
    Key number = *this;
    number.type = Type::Number;
    return number.allowedText() + ", or a table";
  }
  const bool lo = std::isfinite(range.lo), hi = std::isfinite(range.hi);
  auto num = [&](double v) { return type == Type::Integer ? std::to_string(static_cast<long>(v)) : keys::num(v); };
  if (lo && hi) {
    if (!range.lo_open && !range.hi_open) return num(range.lo) + " .. " + num(range.hi);
    return (range.lo_open ? "(" : "[") + num(range.lo) + ", " + num(range.hi) + (range.hi_open ? ")" : "]");
  }
  if (lo) return (range.lo_open ? "> " : ">= ") + num(range.lo);
  if (hi) return (range.hi_open ? "< " : "<= ") + num(range.hi);
  return "any";
}

const Key& Section::operator[](const std::string& name) const {
  for (const Key& k : keys)
    if (k.name == name) return k;
  throw std::logic_error("key table: " + path + " has no key " + name);
}

std::set<std::string> Section::names() const {
  std::set<std::string> n;
  for (const Key& k : keys) n.insert(k.name);
  return n;
}

std::set<std::string> Section::names(const std::vector<std::string>& kinds) const {
  std::set<std::string> n;
  for (const Key& k : keys) {
    bool in = k.applies.empty();
    for (const std::string& kind : kinds) {
      const std::string list = ", " + k.applies + ",";
      in = in || list.find(" " + kind + ",") != std::string::npos;
    }
    if (in) n.insert(k.name);
  }
  return n;
}


double read(const Field& f, const Key& k, double fallback) {
  return k.required ? f.requiredNumber(k.name, k.range) : f.number(k.name, fallback, k.range);
}

int readInteger(const Field& f, const Key& k, int fallback) {
  if (k.required) f[k.name];  // "missing required key" when absent
  return f.integer(k.name, fallback, static_cast<int>(k.range.lo), static_cast<int>(k.range.hi));
}

Vec3 readVector3(const Field& f, const Key& k) {
  const auto v = f[k.name].numbers(3, k.range);
  return Vec3(v[0], v[1], v[2]);
}

std::vector<double> readVector6(const Field& f, const Key& k) { return f[k.name].numbers(6, k.range); }

const std::vector<Section>& table() {
  static const std::vector<Section> t = rows();
  return t;
}

const Section& section(const std::string& path) {
  for (const Section& s : table())
    if (s.path == path) return s;
  throw std::logic_error("key table: no section " + path);
}

std::string markdown(const std::vector<std::string>& paths) {
  bool kinds = false;
  for (const std::string& p : paths)
    for (const Key& k : section(p).keys) kinds |= !k.applies.empty();
  std::ostringstream m;
  m << "| key | unit | default | allowed | " << (kinds ? "applies to | " : "") << "meaning |\n| --- | --- | --- | --- | "
    << (kinds ? "--- | " : "") << "--- |\n";
  for (const std::string& p : paths) {
    // A named object's or a list entry's keys bare, or after the sub-section's path within
    // the first section given; other sections' keys dotted from the root.
    std::string prefix = p + ".";
    if (p.find(".NAME") != std::string::npos || p.find("[]") != std::string::npos)
      prefix = p.rfind(paths.front() + ".", 0) == 0 ? p.substr(paths.front().size() + 1) + "." : "";
    for (const Key& k : section(p).keys) {
      m << "| `" << prefix << k.name << "` | " << k.unit << " | " << k.default_text << " | " << k.allowedText() << " | ";
      if (kinds) m << (k.applies.empty() ? "all" : k.applies) << " | ";
      m << k.doc << " |\n";
    }
  }
  return m.str();
}

namespace {

/// The section at `path`, or none.
const Section* find(const std::string& path) {
  for (const Section& s : table())
    if (s.path == path) return &s;
  return nullptr;
}

/// A number's bounds and default as JSON Schema keywords (after "type": ...).
std::string numberKeywords(const Key& k) {
  std::ostringstream j;
  if (std::isfinite(k.range.lo)) j << ", \"" << (k.range.lo_open ? "exclusiveMinimum" : "minimum") << "\": " << num(k.range.lo);
  if (std::isfinite(k.range.hi)) j << ", \"" << (k.range.hi_open ? "exclusiveMaximum" : "maximum") << "\": " << num(k.range.hi);
  return j.str();
}

/// One section's keys as an object schema, each line indented by `pad`.
std::string objectSchema(const Section& section, const std::string& doc, const std::string& pad) {
  std::ostringstream j;
  j << "{\n" << pad << "  \"description\": " << json(doc) << ",\n" << pad << "  \"type\": \"object\",\n"
    << pad << "  \"additionalProperties\": false,\n";
  std::string required;
  for (const Key& k : section.keys)
    if (k.required && k.applies.empty()) required += (required.empty() ? "" : ", ") + json(k.name);  // by kind: not checked
  if (!required.empty()) j << pad << "  \"required\": [" << required << "],\n";
  j << pad << "  \"properties\": {\n";
  for (std::size_t i = 0; i < section.keys.size(); ++i) {
    const Key& k = section.keys[i];
    const std::string unit = k.unit.empty() || k.unit == "-" ? "" : "[" + k.unit + "]";
    const std::string description = k.doc + (k.doc.empty() || unit.empty() ? "" : " ") + unit +
                                    (k.doc.empty() && unit.empty() ? "" : ". ") + "Default: " + k.default_text + ".";
    const bool has_default = std::isfinite(k.fallback) && (k.type == Type::Boolean || k.type == Type::Choice ||
                                                           k.range.contains(k.fallback));
    j << pad << "    " << json(k.name) << ": {";
    switch (k.type) {
      case Type::Boolean:
        j << "\"type\": \"boolean\", \"default\": " << (k.fallback != 0.0 ? "true" : "false");
        break;
      case Type::Choice:
        j << "\"enum\": [";
        for (std::size_t c = 0; c < k.choices.size(); ++c) j << (c ? ", " : "") << json(k.choices[c]);
        j << "]";
        if (!k.required) j << ", \"default\": " << json(k.default_text);
        break;
      case Type::Number:
      case Type::Integer:
        j << "\"type\": " << (k.type == Type::Integer ? "\"integer\"" : "\"number\"") << numberKeywords(k);
        if (has_default) j << ", \"default\": " << num(k.fallback);
        break;
      case Type::Map:
        if (const Section* inner = find(k.of.empty() ? section.path + "." + k.name : k.of)) {
          if (k.or_none) {
            j << "\"oneOf\": [{\"const\": \"none\"}, " << objectSchema(*inner, "", pad + "    ") << "]";
            break;
          }
          j << objectSchema(*inner, description, pad + "    ").substr(1);  // its own object, opened above
          j << (i + 1 < section.keys.size() ? "," : "") << "\n";
          continue;
        }
        j << (k.or_none ? "\"oneOf\": [{\"const\": \"none\"}, {\"type\": \"object\"}]" : "\"type\": \"object\"");
        break;
      case Type::List:
        j << "\"type\": \"array\"";
        if (const Section* entry = find(k.of.empty() ? section.path + "." + k.name + "[]" : k.of))
          j << ", \"items\": " << objectSchema(*entry, "one entry", pad + "    ");
        break;
      case Type::Objects:
        j << "\"type\": \"object\", \"additionalProperties\": " << objectSchema(keys::section(k.of), "one, by name", pad + "    ");
        break;
      case Type::Text:
        j << "\"type\": \"string\"";
        break;
      case Type::Vector3:
      case Type::Vector2:
      case Type::Vector6: {
        const int n = k.type == Type::Vector3 ? 3 : k.type == Type::Vector2 ? 2 : 6;
        j << "\"type\": \"array\", \"items\": {\"type\": \"number\"" << numberKeywords(k) << "}, \"minItems\": " << n
          << ", \"maxItems\": " << n;
        break;
      }
      case Type::Matrix6:
        j << "\"oneOf\": [{\"type\": \"array\", \"items\": {\"type\": \"number\"}, \"minItems\": 6, \"maxItems\": 6}, "
          << "{\"type\": \"array\", \"minItems\": 6, \"maxItems\": 6, \"items\": {\"type\": \"array\", \"items\": "
          << "{\"type\": \"number\"}, \"minItems\": 6, \"maxItems\": 6}}]";
        break;
      case Type::NameOrList:
        j << "\"oneOf\": [{\"type\": \"string\"}, {\"type\": \"array\", \"items\": {\"type\": \"string\"}, \"minItems\": 1}]";
        break;
      case Type::NumberOrTable:
        j << "\"oneOf\": [{\"type\": \"number\"" << numberKeywords(k) << "}, {\"type\": \"array\", \"minItems\": 2, "
          << "\"items\": {\"type\": \"array\", \"items\": {\"type\": \"number\"}, \"minItems\": 2, \"maxItems\": 2}}]";
        if (has_default) j << ", \"default\": " << num(k.fallback);
        break;
    }
    j << ", \"description\": " << json(description) << "}" << (i + 1 < section.keys.size() ? "," : "") << "\n";
  }
  j << pad << "  }\n" << pad << "}";
  return j.str();
}

}  // namespace

std::string jsonSchema() {
  std::ostringstream j;
  j << "{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\",\n"
    << "  \"title\": \"moorfarm farm file\",\n"
    << "  \"description\": \"Generated by `moorfarm keys --schema` from the key table (src/io/KeyTable.cpp, "
       "src/io/KeyTableObjects.cpp).\",\n"
    << "  \"type\": \"object\",\n  \"additionalProperties\": false,\n  \"properties\": {\n";
  const auto& top = topLevel();
  for (std::size_t i = 0; i < top.size(); ++i) {
    const auto& [name, doc] = top[i];
    const Section* section = nullptr;
    for (const Section& s : table())
      if (topOf(s.path) == name) section = &s;
    j << "    " << json(name) << ": ";
    if (!section)
      j << "{\"description\": " << json(doc) << "}";
    else if (named(section->path))
      j << "{\n      \"description\": " << json(doc) << ",\n      \"type\": \"object\",\n      \"additionalProperties\": "
        << objectSchema(*section, "one " + name.substr(0, name.size() - 1) + ", by name", "      ") << "\n    }";
    else if (listed(section->path)) {
      // A list whose entries may instead be one named alternative ("layout[].grid": an entry
      // {grid: {...}}): one of the two.
      const Section* alternative = nullptr;
      for (const Section& s : table())
        if (s.path.rfind(section->path + ".", 0) == 0) alternative = &s;
      j << "{\n      \"description\": " << json(doc) << ",\n      \"type\": \"array\",\n      \"items\": ";
      if (!alternative) {
        j << objectSchema(*section, "one of the " + name, "      ");
      } else {
        const std::string key = alternative->path.substr(section->path.size() + 1);
        j << "{\"oneOf\": [\n      " << objectSchema(*section, "one of the " + name, "      ") << ",\n      {\"type\": "
          << "\"object\", \"additionalProperties\": false, \"required\": [" << json(key) << "], \"properties\": {"
          << json(key) << ": " << objectSchema(*alternative, "one " + key + " of the " + name, "        ") << "}}]}";
      }
      j << "\n    }";
    }
    else
      j << objectSchema(*section, doc, "    ");
    j << (i + 1 < top.size() ? "," : "") << "\n";
  }
  j << "  }\n}\n";
  return j.str();
}

}  // namespace moorfarm::io::keys
