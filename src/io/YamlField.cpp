#include "io/YamlField.hpp"

#include <algorithm>
#include <filesystem>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/Error.hpp"
#include "io/InputLog.hpp"

namespace moorfarm::io {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string describeValue(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

std::string joinPath(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

}  // namespace

std::string Range::describe() const {
  std::string s;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    s = fmt(lo) + (lo_open ? " < x " : " <= x ") + (hi_open ? "< " : "<= ") + fmt(hi);
  else if (has_lo)
    s = std::string(lo_open ? "> " : ">= ") + fmt(lo);
  else if (has_hi)
    s = std::string(hi_open ? "< " : "<= ") + fmt(hi);
  else
    s = "any finite number";
  if (*unit) s += std::string(" [") + unit + "]";
  return s;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

Range positive(const char* unit) { return Range{0.0, INFINITY, true, false, unit}; }
Range nonNegative(const char* unit) { return Range{0.0, INFINITY, false, false, unit}; }
Range any(const char* unit) { return Range{-INFINITY, INFINITY, false, false, unit}; }

Field::Field(YAML::Node node, std::string path, std::shared_ptr<const YamlContext> ctx)
    : node_(std::move(node)), path_(std::move(path)), ctx_(std::move(ctx)) {}

std::string Field::location() const {
  // Paths spell list elements as failures[0].time; overrides as failures.0.time.
  std::string dotted;
  for (char c : path_) {
    if (c == '[')
      dotted += '.';
    else if (c != ']')
      dotted += c;
  }
  for (const auto& [key, text] : ctx_->overrides) {
    if (dotted == key || dotted.rfind(key + ".", 0) == 0)
      return ctx_->origin + " (--set " + key + "=" + text + ")";
  }
  const YAML::Mark m = node_.Mark();
  if (m.is_null()) return ctx_->file;
  return ctx_->file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void Field::fail(const std::string& what) const {
  throw InputError(location() + ": " + (path_.empty() ? "(top level)" : path_) + ": " + what);
}

std::vector<std::string> Field::mapKeys() const {
  if (!node_.IsMap()) fail("expected a mapping of names to entries, found " + describeValue(node_));
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      Field dup(kv.first, joinPath(path_, key), ctx_);
      dup.fail("duplicate key '" + key + "'; every name may appear only once");
    }
    keys.push_back(key);
  }
  return keys;
}

void Field::expectMap(const std::set<std::string>& allowed) const {
  for (const std::string& key : mapKeys()) {
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Field bad(node_[key], joinPath(path_, key), ctx_);
    // Point at the key itself: find its node in the mapping.
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) bad = Field(kv.first, joinPath(path_, key), ctx_);
    bad.fail("unknown key '" + key + "'; allowed keys here: " + list);
  }
}

bool Field::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

Field Field::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping, found " + describeValue(node_));
  if (!has(key)) fail("missing required key '" + key + "'");
  return Field(node_[key], joinPath(path_, key), ctx_);
}

std::vector<Field> Field::items() const {
  if (!node_.IsSequence()) fail("expected a list, found " + describeValue(node_));
  std::vector<Field> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", ctx_);
  return out;
}

double Field::number(const Range& r) const {
  if (!node_.IsScalar()) fail("expected a number, found " + describeValue(node_) + "; allowed: " + r.describe());
  const std::string& s = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    fail("'" + s + "' is not a number; allowed: " + r.describe());
  if (!r.contains(v)) fail(fmt(v) + " is out of range; allowed: " + r.describe());
  return v;
}

double Field::number(const std::string& key, double fallback, const Range& r) const {
  return has(key) ? (*this)[key].number(r) : fallback;
}

double Field::requiredNumber(const std::string& key, const Range& r) const {
  return (*this)[key].number(r);
}

int Field::integer(const std::string& key, int fallback, int lo, int hi) const {
  if (!has(key)) return fallback;
  const Field f = (*this)[key];
  const Range r{double(lo), double(hi), false, false, ""};
  const double v = f.number(r);
  if (v != std::floor(v)) f.fail(fmt(v) + " is not a whole number; allowed: integers " + r.describe());
  return static_cast<int>(v);
}

bool Field::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const Field f = (*this)[key];
  const std::string s = f.isScalar() ? f.node_.Scalar() : "";
  if (s == "true") return true;
  if (s == "false") return false;
  f.fail("expected true or false, found " + describeValue(f.node_));
}

std::string Field::text() const {
  if (!node_.IsScalar()) fail("expected a name or text, found " + describeValue(node_));
  return node_.Scalar();
}

std::string Field::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].text() : fallback;
}

std::string Field::choice(const std::string& key, const std::string& fallback,
                          const std::vector<std::string>& allowed) const {
  if (!has(key)) {
    if (!fallback.empty()) return fallback;
    (*this)[key];  // reports the missing key
  }
  const Field f = (*this)[key];
  const std::string v = f.text();
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  f.fail("'" + v + "' is not allowed; allowed: " + list);
}

std::vector<double> Field::numbers(std::size_t n, const Range& r) const {
  const auto elems = items();
  if (elems.size() != n)
    fail("expected a list of " + std::to_string(n) + " numbers, found " +
         std::to_string(elems.size()) + " entries");
  std::vector<double> out;
  for (const auto& e : elems) out.push_back(e.number(r));
  return out;
}

Vec3 Field::vec3(const char* unit) const {
  const auto v = numbers(3, any(unit));
  return Vec3(v[0], v[1], v[2]);
}

std::vector<std::vector<double>> Field::table(std::size_t columns, std::size_t min_rows, bool increasing) const {
  const auto rows = items();
  if (rows.size() < min_rows)
    fail("a table needs at least " + std::to_string(min_rows) + " rows, found " +
         std::to_string(rows.size()));
  std::vector<std::vector<double>> out;
  for (const auto& row : rows) {
    out.push_back(row.numbers(columns, any("")));
    if (increasing && out.size() > 1 && !(out.back()[0] > out[out.size() - 2][0]))
      row.fail("the first column must increase strictly from row to row; " +
               fmt(out.back()[0]) + " follows " + fmt(out[out.size() - 2][0]));
  }
  return out;
}

namespace {

/// The document with the --set overrides applied; `ctx` remembers them for messages.
Field withOverrides(YAML::Node root, const std::shared_ptr<YamlContext>& ctx, const std::vector<std::string>& overrides,
                    const std::string& origin) {
  if (!root.IsMap()) throw InputError(ctx->file + ": the farm description must be a YAML mapping");
  for (const std::string& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(origin + ": --set '" + ov + "': expected KEY.PATH=VALUE");
    const std::string path = ov.substr(0, eq), text = ov.substr(eq + 1);
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw InputError(origin + ": --set '" + ov + "': the value is not valid YAML: " + e.msg);
    }
    // An empty or null value read as "not given" and left the default in place unnoticed.
    if (!value.IsDefined() || value.IsNull())
      throw InputError(origin + ": --set '" + ov + "': no value (empty or null); give one, or leave the key out for its default");
    std::vector<std::string> keys;
    std::stringstream ss(path);
    for (std::string k; std::getline(ss, k, '.');) {
      if (k.empty()) throw InputError(origin + ": --set '" + ov + "': empty key in the path");
      keys.push_back(k);
    }
    // Walk down, creating mappings where the path does not exist yet; a number indexes a list
    // (failures.0.time=250).
    auto isIndex = [](const std::string& k) {
      return !k.empty() && std::all_of(k.begin(), k.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    };
    auto child = [&](YAML::Node& node, const std::string& k, bool last) -> YAML::Node {
      if (node.IsSequence()) {
        if (!isIndex(k) || k.size() > 9 || std::stoul(k) >= node.size())
          throw InputError(origin + ": --set '" + ov + "': '" + k + "' is not an index of the list (0 to " +
                           std::to_string(node.size() - 1) + ")");
        return node[std::stoul(k)];
      }
      if (!node.IsMap())
        throw InputError(origin + ": --set '" + ov + "': '" + k + "' is not inside a mapping or list");
      if (!last && (!node[k].IsDefined() || node[k].IsNull())) node[k] = YAML::Node(YAML::NodeType::Map);
      return node[k];
    };
    YAML::Node cur = root;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      YAML::Node next = child(cur, keys[i], false);
      cur.reset(next);
    }
    if (cur.IsSequence()) {
      YAML::Node slot = child(cur, keys.back(), true);
      slot = value;
    } else {
      if (!cur.IsMap())
        throw InputError(origin + ": --set '" + ov + "': the parent of '" + keys.back() + "' is not a mapping");
      cur[keys.back()] = value;
    }
    ctx->overrides[path] = text;
  }
  return Field(root, "", ctx);
}

std::shared_ptr<YamlContext> context(const std::string& file, const std::string& origin) {
  auto ctx = std::make_shared<YamlContext>();
  ctx->file = file;
  ctx->origin = origin;
  return ctx;
}

}  // namespace

std::string inputFileProblem(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::filename_too_long) return "the name is too long for the file system";
  if (ec || !fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "it is a directory, not a file";
  if (!fs::is_regular_file(st)) return "it is not a regular file (a device, pipe or socket)";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "its size cannot be read";
  if (size > kMaxInputBytes)
    return "it is " + std::to_string(size) + " bytes; input files are read up to " + std::to_string(kMaxInputBytes) + " bytes";
  return "";
}

Field loadYaml(const std::string& file, const std::vector<std::string>& overrides, const std::string& origin) {
  if (const std::string problem = inputFileProblem(file); !problem.empty())
    throw InputError(file + ": cannot open the file: " + problem);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
    InputLog::record(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  return withOverrides(root, context(file, origin), overrides, origin);
}

Field loadYamlText(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                   const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return withOverrides(root, context(name, origin), overrides, origin);
}

}  // namespace moorfarm::io
