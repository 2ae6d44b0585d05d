#include "io/FarmReader.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/Error.hpp"
#include "io/FarmParts.hpp"
#include "io/InputLog.hpp"
#include "io/Keys.hpp"
#include "io/MoorDynDeck.hpp"
#include "io/YamlField.hpp"

namespace moorfarm::io {

using system::FarmSpec;

namespace {

/// Does the YAML file at `path` define the first two keys of the dotted override `ov`?
bool definesOverride(const std::string& path, const std::string& ov) {
  const std::string key_path = ov.substr(0, ov.find('='));
  const auto dot1 = key_path.find('.');
  if (dot1 == std::string::npos) return false;
  const auto dot2 = key_path.find('.', dot1 + 1);
  const std::string k0 = key_path.substr(0, dot1);
  const std::string k1 = key_path.substr(dot1 + 1, dot2 == std::string::npos ? std::string::npos : dot2 - dot1 - 1);
  try {
    const YAML::Node doc = YAML::LoadFile(path);
    return doc.IsMap() && doc[k0].IsMap() && doc[k0][k1].IsDefined();
  } catch (const YAML::Exception&) {
    return false;  // reported properly when the file is read
  }
}

}  // namespace

namespace {
FarmSpec readFarmUnguarded(const std::string& file, const std::vector<std::string>& overrides, const std::string& origin);
}  // namespace

FarmSpec readFarm(const std::string& file, const std::vector<std::string>& overrides, const std::string& origin) {
  // yaml-cpp accepts some malformed documents (a flow map with a double comma) and fails only
  // when they are walked: that is bad input too, named by file and, where known, position.
  try {
    return readFarmUnguarded(file, overrides, origin);
  } catch (const YAML::Exception& e) {
    const std::string at = e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw InputError(file + at + ": malformed YAML: " + e.msg);
  }
}

namespace {
FarmSpec readFarmUnguarded(const std::string& file, const std::vector<std::string>& overrides, const std::string& origin) {
  // An override such as templates.oc4.lines.L1.segments=40 goes to the file that defines
  // templates.oc4, which may be an included one; every other override goes to the farm file.
  const std::string base_dir = std::filesystem::path(file).parent_path().string();
  InputLog inputs;  // every file read from here on goes to spec.inputs
  // A MoorDyn deck is read as the farm description it imports to (io/MoorDynDeck.hpp).
  std::optional<DeckImport> deck;
  if (isMoorDynDeck(file)) deck = importMoorDyn(file);
  std::vector<std::string> include_paths;
  if (!deck) {
    const Field plain = loadYaml(file, {});
    if (plain.has("include"))
      for (const Field& inc : plain["include"].items()) {
        include_paths.push_back((std::filesystem::path(base_dir) / inc.text()).string());
        if (const std::string problem = inputFileProblem(include_paths.back()); !problem.empty())
          inc.fail("included file '" + include_paths.back() + "': " + problem);
      }
  }
  std::vector<std::vector<std::string>> include_overrides(include_paths.size());
  std::vector<std::string> own_overrides;
  for (const std::string& ov : overrides) {
    bool taken = false;
    for (std::size_t i = 0; i < include_paths.size() && !taken; ++i)
      if (definesOverride(include_paths[i], ov)) {
        include_overrides[i].push_back(ov);
        taken = true;
      }
    if (!taken) own_overrides.push_back(ov);
  }
  const Field root = deck ? loadYamlText(deck->yaml, file + " (imported from MoorDyn)", own_overrides, origin)
                          : loadYaml(file, own_overrides, origin);
  std::set<std::string> top;
  for (const auto& [name, doc] : keys::topLevel()) top.insert(name);
  root.expectMap(top);
  FarmSpec spec;
  spec.source = file;
  if (deck) spec.warnings = deck->warnings;
  spec.environment = farm::readEnvironment(root["environment"], base_dir);

  // Included files contribute line types and templates (the reusable pieces in configs/).
  std::vector<Field> sources;
  if (root.has("include")) {
    const auto includes = root["include"].items();
    for (std::size_t i = 0; i < includes.size(); ++i) {
      const Field& inc = includes[i];
      const std::string path = (std::filesystem::path(base_dir) / inc.text()).string();
      if (!std::filesystem::exists(path)) inc.fail("included file '" + path + "' does not exist");
      Field sub = loadYaml(path, i < include_overrides.size() ? include_overrides[i] : std::vector<std::string>{}, origin);
      sub.expectMap({"line_types", "rod_types", "templates"});
      sources.push_back(sub);
    }
  }
  sources.push_back(root);
  farm::buildFarm(root, sources, base_dir, spec);
  // A fixed or free point below the seabed starts its lines inside it, where the contact spring
  // pushes their nodes out: said, not refused (an embedded anchor is below it).
  for (const model::Point& p : spec.points) {
    if (p.kind != model::PointKind::Fixed && p.kind != model::PointKind::Free) continue;
    const double bed = spec.environment.seabedAt(p.position.x(), p.position.y()), below = bed - p.position.z();
    if (below > 0.01)
      spec.warnings.push_back("point " + p.name + " at z = " + keys::num(p.position.z()) + " m is " + keys::num(below) +
                              " m below the seabed there (z = " + keys::num(bed) + " m at x = " +
                              keys::num(p.position.x()) + ", y = " + keys::num(p.position.y()) +
                              " m): its lines start inside it, where the seabed's contact pushes their nodes out");
  }

  if (root.has("solver")) farm::readSolver(root["solver"], spec.solver);
  // A winch must leave its line a length over the whole run.
  for (const system::LineSpec& l : spec.lines) {
    if (l.length_rate >= 0.0) continue;
    const double end = l.length + l.length_rate * spec.solver.duration;
    if (end > 0.0) continue;
    const std::string text = "line " + l.name + ": length " + keys::num(l.length) + " m at length_rate " +
                             keys::num(l.length_rate) + " m/s reaches 0 at t = " + keys::num(-l.length / l.length_rate) +
                             " s, within solver.duration = " + keys::num(spec.solver.duration) +
                             " s; allowed: a rate that leaves it a length to the end, or a shorter run";
    if (root.has("lines") && root["lines"].has(l.name) && root["lines"][l.name].has("length_rate"))
      root["lines"][l.name]["length_rate"].fail(text);
    root.fail(text);
  }
  if (root.has("statics")) farm::readStatics(root["statics"], spec.statics);
  if (root.has("output")) farm::readOutput(root["output"], spec.output);
  spec.inputs = inputs.files();
  return spec;
}
}  // namespace

}  // namespace moorfarm::io
