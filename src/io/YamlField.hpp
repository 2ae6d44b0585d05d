#pragma once
// Strict access to a YAML document: every value read through a Field knows its file, line,
// column and dotted key path, so any complaint names all of them: a message a user can act on without a debugger.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::io {

/// The allowed interval of a number, with its unit, for checks and messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself is not allowed
  bool hi_open = false;
  const char* unit = "";
  std::string describe() const;
  bool contains(double v) const;
};
Range positive(const char* unit);      ///< > 0
Range nonNegative(const char* unit);   ///< >= 0
Range any(const char* unit);

/// Shared by every Field of one document: the file name and the keys set on the command line.
struct YamlContext {
  std::string file;
  std::map<std::string, std::string> overrides;  ///< dotted path -> text given with --set
  std::string origin = "command line";            ///< where the overrides came from, for messages
};

class Field {
 public:
  Field(YAML::Node node, std::string path, std::shared_ptr<const YamlContext> ctx);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  /// "file:line:col: path: what" as an InputError.
  [[noreturn]] void fail(const std::string& what) const;
  /// Where this value came from: "file:line:col" or "command line (--set path=value)".
  std::string location() const;

  /// Require a mapping whose keys are all in `allowed` and none repeated.
  void expectMap(const std::set<std::string>& allowed) const;
  /// Require a mapping with any keys (names of user objects), none repeated; keys in order.
  std::vector<std::string> mapKeys() const;
  bool has(const std::string& key) const;
  Field operator[](const std::string& key) const;  ///< required child
  std::vector<Field> items() const;                ///< elements of a sequence

  double number(const Range& r) const;
  double number(const std::string& key, double fallback, const Range& r) const;
  double requiredNumber(const std::string& key, const Range& r) const;
  int integer(const std::string& key, int fallback, int lo, int hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text() const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `allowed`; the message lists them.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  /// A sequence of exactly n numbers.
  std::vector<double> numbers(std::size_t n, const Range& r) const;
  Vec3 vec3(const char* unit) const;
  /// Rows of `columns` numbers, at least `min_rows`, first column strictly increasing unless
  /// `increasing` is false.
  std::vector<std::vector<double>> table(std::size_t columns, std::size_t min_rows, bool increasing = true) const;

 private:
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlContext> ctx_;
};

/// The largest input file moorfarm reads (a farm, an include, a job, a MoorDyn deck, a table) [bytes].
constexpr std::uintmax_t kMaxInputBytes = 256u << 20;

/// Why `path` cannot be read as an input file, or "" when it can: it must name a regular file
/// (not a directory, device or pipe: /dev/zero would be read without end) of at most
/// kMaxInputBytes, within the system's name-length limits.
std::string inputFileProblem(const std::string& path);

/// Load a YAML file, apply "dotted.key=value" overrides, and return the root Field.
/// Throws InputError naming the position of a syntax error or a malformed override.
Field loadYaml(const std::string& file, const std::vector<std::string>& overrides,
               const std::string& origin = "command line");

/// The same for a document held in memory (an imported MoorDyn deck); messages call it `name`.
Field loadYamlText(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                   const std::string& origin = "command line");

}  // namespace moorfarm::io
