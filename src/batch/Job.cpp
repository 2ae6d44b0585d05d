#include "batch/Job.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/Error.hpp"
#include "core/Random.hpp"
#include "io/FarmReader.hpp"
#include "io/YamlField.hpp"

namespace moorfarm::batch {

namespace {

using core::splitmix64;

/// A YAML value as the text --set takes (flow style: numbers, strings, lists, maps).
std::string flowText(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

double uniformDraw(std::uint64_t seed, int c, int k) {
  const std::uint64_t key = splitmix64(splitmix64(seed) ^ (static_cast<std::uint64_t>(c) << 20) ^ static_cast<std::uint64_t>(k));
  return static_cast<double>(key >> 11) * 0x1.0p-53;
}

namespace {
Job readJobUnguarded(const std::string& path, const std::vector<std::string>& extra);
}  // namespace

Job readJob(const std::string& path, const std::vector<std::string>& extra) {
  try {
    return readJobUnguarded(path, extra);
  } catch (const YAML::Exception& e) {  // a malformed document yaml-cpp fails on only when walked
    const std::string at = e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw InputError(path + at + ": malformed YAML: " + e.msg);
  }
}

namespace {
Job readJobUnguarded(const std::string& path, const std::vector<std::string>& extra) {
  const io::Field root = io::loadYaml(path, {});
  root.expectMap({"farm", "set", "matrix", "monte_carlo", "series", "ranks_per_case"});
  Job job;
  job.source = path;
  const auto dir = std::filesystem::path(path).parent_path();
  job.farm = (dir / root["farm"].text()).lexically_normal().string();
  if (const std::string problem = io::inputFileProblem(job.farm); !problem.empty())
    root["farm"].fail("the farm file '" + job.farm + "': " + problem);
  std::vector<std::string> common;
  if (root.has("set")) {
    const io::Field s = root["set"];
    for (const std::string& key : s.mapKeys()) common.push_back(key + "=" + flowText(s[key].node()));
  }
  common.insert(common.end(), extra.begin(), extra.end());
  if (root.has("series")) {
    for (const io::Field& item : root["series"].items()) {
      const std::string name = item.text();
      if (name == "line_tension") job.series.line_tension = true;
      else if (name == "body_pose") job.series.body_pose = true;
      else if (name == "wave_elevation") job.series.wave_elevation = true;
      else item.fail("unknown series '" + name + "'; allowed: line_tension, body_pose, wave_elevation");
    }
  }
  if (root.has("ranks_per_case")) job.ranks_per_case = root.integer("ranks_per_case", 0, 1, 1000000);
  // The matrix: entries in file order, each a list of values; the product, first entry
  // slowest. An entry whose key lists several keys ("a, b") varies them together: each of
  // its values is a list with one value per key.
  struct Axis {
    std::vector<std::string> keys;
    std::vector<std::vector<std::string>> values;  // [value][key]
  };
  std::vector<Axis> axes;
  if (root.has("matrix")) {
    const io::Field m = root["matrix"];
    for (const std::string& entry : m.mapKeys()) {
      const auto items = m[entry].items();
      if (items.empty()) m[entry].fail("a matrix entry needs at least one value");
      Axis axis;
      std::stringstream split(entry);
      for (std::string k; std::getline(split, k, ',');) {
        k.erase(0, k.find_first_not_of(' '));
        k.erase(k.find_last_not_of(' ') + 1);
        if (k.empty()) m[entry].fail("an empty key in '" + entry + "'");
        axis.keys.push_back(k);
      }
      for (const io::Field& v : items) {
        if (axis.keys.size() == 1) {
          axis.values.push_back({flowText(v.node())});
          continue;
        }
        const auto tuple = v.items();
        if (tuple.size() != axis.keys.size())
          v.fail("'" + entry + "' varies " + std::to_string(axis.keys.size()) + " keys together: each value must be a list of " +
                 std::to_string(axis.keys.size()) + " values, one per key");
        axis.values.emplace_back();
        for (const io::Field& t : tuple) axis.values.back().push_back(flowText(t.node()));
      }
      axes.push_back(axis);
    }
  }
  // Monte Carlo: `samples` draws per matrix entry of every `vary` key.
  int samples = 1;
  std::uint64_t seed = 1;
  struct Vary {
    std::string key, kind;
    std::vector<double> args;
    std::vector<std::string> choices;
  };
  std::vector<Vary> vary;
  if (root.has("monte_carlo")) {
    const io::Field mc = root["monte_carlo"];
    mc.expectMap({"samples", "seed", "vary"});
    samples = mc.integer("samples", 1, 1, 10000000);
    seed = static_cast<std::uint64_t>(mc.integer("seed", 1, 0, 2000000000));
    const io::Field vs = mc["vary"];
    for (const std::string& key : vs.mapKeys()) {
      const io::Field d = vs[key];
      const auto kinds = d.mapKeys();
      if (kinds.size() != 1) d.fail("give one distribution: uniform: [lo, hi], normal: [mean, std], integer: [lo, hi] or choice: [...]");
      Vary v{key, kinds[0], {}, {}};
      if (v.kind == "uniform" || v.kind == "normal" || v.kind == "integer") {
        v.args = d[v.kind].numbers(2, io::any("-"));
        if (v.kind != "normal" && !(v.args[1] >= v.args[0])) d[v.kind].fail("the upper end must not be below the lower");
        if (v.kind == "normal" && !(v.args[1] >= 0.0)) d[v.kind].fail("the standard deviation must be >= 0");
      } else if (v.kind == "choice") {
        for (const io::Field& c : d["choice"].items()) v.choices.push_back(flowText(c.node()));
        if (v.choices.empty()) d["choice"].fail("a choice needs at least one value");
      } else {
        d.fail("unknown distribution '" + v.kind + "'; allowed: uniform, normal, integer, choice");
      }
      vary.push_back(v);
    }
  }
  std::size_t entries = 1;
  for (const auto& a : axes) entries *= a.values.size();
  if (entries * samples > 10000000) root.fail("the job expands to more than 10 million cases");
  for (std::size_t e = 0; e < entries; ++e) {
    for (int s = 0; s < samples; ++s) {
      Case c;
      c.index = static_cast<int>(job.cases.size());
      c.overrides = common;
      std::size_t rest = e;
      std::vector<std::size_t> picked(axes.size());
      for (std::size_t j = axes.size(); j-- > 0;) {  // last entry fastest
        picked[j] = rest % axes[j].values.size();
        rest /= axes[j].values.size();
      }
      for (std::size_t j = 0; j < axes.size(); ++j) {
        for (std::size_t k = 0; k < axes[j].keys.size(); ++k) {
          const std::string& key = axes[j].keys[k];
          const std::string& value = axes[j].values[picked[j]][k];
          c.overrides.push_back(key + "=" + value);
          c.varied.emplace_back(key, value);
        }
      }
      for (std::size_t k = 0; k < vary.size(); ++k) {
        const Vary& v = vary[k];
        const double u = uniformDraw(seed, c.index, static_cast<int>(2 * k));
        std::string text;
        if (v.kind == "uniform") {
          text = number(v.args[0] + (v.args[1] - v.args[0]) * u);
        } else if (v.kind == "integer") {
          const double span = std::floor(v.args[1]) - std::ceil(v.args[0]) + 1.0;
          text = number(std::ceil(v.args[0]) + std::min(span - 1.0, std::floor(u * span)));
        } else if (v.kind == "normal") {  // Box-Muller on two draws
          const double u2 = uniformDraw(seed, c.index, static_cast<int>(2 * k + 1));
          text = number(v.args[0] + v.args[1] * std::sqrt(-2.0 * std::log(1.0 - u)) * std::cos(2.0 * M_PI * u2));
        } else {
          text = v.choices[std::min(v.choices.size() - 1, static_cast<std::size_t>(u * v.choices.size()))];
        }
        c.overrides.push_back(v.key + "=" + text);
        c.varied.emplace_back(v.key, text);
      }
      for (const auto& [key, value] : c.varied) c.label += (c.label.empty() ? "" : " ") + key + "=" + value;
      if (c.label.empty()) c.label = "(the base farm)";
      job.cases.push_back(c);
    }
  }
  // FNV-1a over the job's text, the text of every file the farm is read from (itself, its
  // includes, its tables: a changed include must not be resumed into results made without
  // the change) and every case's overrides. A farm that does not read hashes as its own text;
  // its cases then fail with the reason.
  std::vector<std::string> inputs = {job.farm};
  try {
    inputs = io::readFarm(job.farm, common).inputs;
  } catch (const InputError&) {
  }
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](const std::string& bytes) {
    for (unsigned char ch : bytes) h = (h ^ ch) * 0x100000001b3ULL;
    h = (h ^ 0xff) * 0x100000001b3ULL;  // a separator, so ("ab", "c") differs from ("a", "bc")
  };
  auto fileText = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  mix(fileText(path));
  for (const std::string& file : inputs) mix(fileText(file));
  for (const Case& c : job.cases)
    for (const std::string& o : c.overrides) mix(o);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  job.digest = hex;
  return job;
}
}  // namespace

}  // namespace moorfarm::batch
