// The MoorDyn deck importer's water kinematics and seabed: the WaveKin, Currents and SeafloorFile
// options and the files they read, as moorfarm's environment.waves (listed components),
// environment.current_field and environment.seabed.bathymetry. MoorDyn precomputes these on a grid (water_grid.txt) and
// interpolates it linearly; moorfarm evaluates the same sea at every node (its wave cache, or
// the exact sum) and the same current on the file's own grid, so the grid file is not read.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "core/Types.hpp"
#include "env/Waves.hpp"
#include "io/InputLog.hpp"
#include "io/MoorDynDeckParts.hpp"
#include "io/YamlField.hpp"

namespace moorfarm::io::deck {

namespace {
constexpr double kDeg = 180.0 / kPi;
}  // namespace

std::vector<std::vector<double>> DeckReader::sideFile(const Row& r, const std::string& file, const std::string& option,
                                                      std::size_t skip, std::string& path) const {
  path = (std::filesystem::path(base_dir_) / file).string();
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    fail(r, 0, option + " reads " + path + ": " + problem);
  std::ifstream in(path);
  InputLog::record(path);
  std::vector<std::vector<double>> lines;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    std::vector<double> v;
    if (n > skip) {
      std::istringstream ls(line);
      std::string word;
      while (ls >> word) {
        char* end = nullptr;
        const double x = std::strtod(word.c_str(), &end);
        if (*end != '\0' || !std::isfinite(x)) sideFail(path, n, option, r, "'" + word + "' is not a number");
        v.push_back(x);
      }
    }
    lines.push_back(std::move(v));
  }
  return lines;
}

void DeckReader::readWaterKinematics() {
  if (wave_kin_row_) {
    const Row& r = *wave_kin_row_;
    const std::string v = r.fields[0].text;
    if (v == "1") {
      // Waves driven through MoorDyn's API by its host: none unless the host sets them.
      warnings_.push_back(name_ + ":" + std::to_string(r.line) +
                          ": WaveKin 1 (the wave kinematics given by the host through MoorDyn's API) imported as "
                          "still water: moorfarm's sea is its own (environment.waves, environment.current), which "
                          "a coupled code does not set");
    } else if (v == "2" || v == "7") {
      readWaveFrequencies(r, v == "2" ? 2 : 7);
    } else if (v == "3") {
      readWaveElevation(r);
    } else {
      fail(r, 0, "WaveKin " + v + ": allowed: 0 (still water), 1 (from the host: imported as still water), 2 (wave "
                 "spectrum, wave_frequencies.txt), 3 (elevation record, wave_elevation.txt), 7 (components, "
                 "wave_frequencies.txt); MoorDyn has no 4, 5 or 6 either");
    }
  }
  if (currents_row_) {
    const Row& r = *currents_row_;
    const std::string v = r.fields[0].text;
    if (v != "1" && v != "2" && v != "3" && v != "4" && v != "5")
      fail(r, 0, "Currents " + v + ": allowed: 0 (none), 1 or 3 (a steady profile, current_profile.txt), 2 or 4 (a "
                 "profile in time, current_profile_dynamic.txt), 5 (a grid in x, y, z, t, current_profile_4d.txt)");
    readCurrents(r, std::atoi(v.c_str()));
  }
}

void DeckReader::readWaveFrequencies(const Row& r, int mode) {
  // wave_frequencies.txt: rows of omega [rad/s], the complex amplitude A (real, imaginary part)
  // [m] and an optional heading beta [rad], the first row omega 0.
  // WaveKin 7 sums the rows as given: the elevation sum |A| sin(omega t - k x' + arg A).
  // WaveKin 2 first interpolates A and beta linearly onto frequencies i dw, dw the rows'
  // smallest spacing, up to the last row's, and inverse-FFTs them over its grid: the elevation
  // sum |A| cos(omega t - k x' + arg A) (the same sum at the grid's points and times, which it
  // interpolates linearly in between).
  // As moorfarm's listed components (eta = a cos(k x' - omega t + phase)): a = |A|, phase =
  // pi/2 - arg A (7) or -arg A (2); kinematics with Wheeler stretching, as MoorDyn's.
  const std::string option = "WaveKin " + std::to_string(mode);
  std::string path;
  const auto lines = sideFile(r, "wave_frequencies.txt", option, 0, path);
  std::vector<std::array<double, 4>> given;  // omega, Re A, Im A, beta
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const auto& v = lines[n];
    if (v.empty()) continue;
    auto where = [&](const std::string& what) { sideFail(path, n + 1, option, r, what); };
    if (v.size() != 3 && v.size() != 4)
      where("expected 3 or 4 numbers: omega [rad/s], the amplitude's real and imaginary parts [m], heading [rad]");
    if (v[0] < 0.0) where("omega must be >= 0 rad/s");
    if (!given.empty() && !(v[0] > given.back()[0])) where("the frequencies must increase from row to row");
    given.push_back({v[0], v[1], v[2], v.size() == 4 ? v[3] : 0.0});
  }
  if (given.empty()) fail(r, 0, option + ": " + path + " lists no wave component");
  const std::string start = name_ + ":" + std::to_string(r.line) + ": " + option;
  if (mode == 7) {
    for (const auto& g : given) {
      const double amplitude = std::hypot(g[1], g[2]);
      if (g[0] == 0.0 || amplitude == 0.0) continue;  // the mean level, or nothing
      wave_components_.push_back({g[0], amplitude, (0.5 * kPi - std::atan2(g[2], g[1])) * kDeg, g[3] * kDeg});
    }
  } else {
    if (given.size() < 2 || given[0][0] != 0.0)
      fail(r, 0, option + ": " + path + " must start at omega 0 and list at least two frequencies (MoorDyn's rule)");
    double dw = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < given.size(); ++i) dw = std::min(dw, given[i][0] - given[i - 1][0]);
    const auto nw = static_cast<std::size_t>(std::floor(given.back()[0] / dw)) + 1;
    std::size_t j = 1;
    for (std::size_t i = 0; i < nw; ++i) {
      const double w = static_cast<double>(i) * dw;
      while (j + 1 < given.size() && w > given[j][0]) ++j;
      const double f = std::clamp((w - given[j - 1][0]) / (given[j][0] - given[j - 1][0]), 0.0, 1.0);
      const std::complex<double> a(given[j - 1][1] + f * (given[j][1] - given[j - 1][1]),
                                   given[j - 1][2] + f * (given[j][2] - given[j - 1][2]));
      const double beta = given[j - 1][3] + f * (given[j][3] - given[j - 1][3]);
      if (std::abs(a) == 0.0) continue;
      if (i == 0 || i + 1 == nw) {
        warnings_.push_back(start + ": the " + (i == 0 ? "zero-frequency (mean level)" : "highest (Nyquist)") +
                            " row's amplitude is not 0: MoorDyn's inverse FFT keeps half its real part" +
                            (i == 0 ? ", a shift of the mean water level, which moorfarm leaves out"
                                    : "; moorfarm takes the component as given"));
        if (i == 0) continue;
      }
      wave_components_.push_back({w, std::abs(a), -std::arg(a) * kDeg, beta * kDeg});
    }
  }
  if (mode == 2) {
    // The interpolation's round-off leaves amplitudes of 1e-15 of the largest between rows of
    // zeros; they are no part of the sea.
    double largest = 0.0;
    for (const auto& c : wave_components_) largest = std::max(largest, c[1]);
    wave_components_.erase(std::remove_if(wave_components_.begin(), wave_components_.end(),
                                          [&](const auto& c) { return c[1] <= 1e-12 * largest; }),
                           wave_components_.end());
  }
  if (wave_components_.empty()) fail(r, 0, option + ": " + path + " lists no wave component with an amplitude");
  warnings_.push_back(start + " imported as environment.waves type listed: " + std::to_string(wave_components_.size()) +
                      " components from " + path +
                      (mode == 2 ? " (interpolated onto MoorDyn's evenly spaced frequencies), summed at every node "
                                   "instead of interpolated on MoorDyn's grid (water_grid.txt, not read)"
                                 : ", summed exactly at every node as MoorDyn does") +
                      ", Wheeler-stretched, without a start-up ramp");
}

void DeckReader::readWaveElevation(const Row& r) {
  // WaveKin 3: wave_elevation.txt, rows of t [s] and the elevation [m] at the origin. MoorDyn
  // samples it every dtWave from t = 0 to its last time (linear in between), drops the last
  // sample of an odd count, FFTs the samples and keeps the frequencies up to 0.5 Hz: the same
  // Fourier series as moorfarm's `elevation` sea (env::recordComponents) of that many samples.
  std::string path;
  const auto lines = sideFile(r, "wave_elevation.txt", "WaveKin 3", 0, path);
  std::vector<double> t, eta;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const auto& v = lines[n];
    if (v.empty()) continue;
    auto where = [&](const std::string& what) { sideFail(path, n + 1, "WaveKin 3", r, what); };
    if (v.size() < 2) where("expected 2 numbers: t [s], elevation [m]");
    if (!t.empty() && !(v[0] > t.back())) where("the times must increase from row to row");
    t.push_back(v[0]);
    eta.push_back(v[1]);
  }
  if (t.size() < 2 || !(t.back() > 0.0)) fail(r, 0, "WaveKin 3: " + path + " needs at least two rows reaching past t = 0");
  // MoorDyn's samples start at t = 0 (the record held before its first row).
  long long count = static_cast<long long>(std::floor(t.back() / dt_wave_)) + 1;
  if (count % 2 != 0) --count;
  if (count < 2) fail(r, 0, "WaveKin 3: " + path + " is shorter than two dtWave steps (" + shortest(dt_wave_) + " s)");
  double mean = 0.0;
  for (const auto& c : env::recordComponents(t, eta, 0.0, dt_wave_, static_cast<int>(count), kPi, 0.0, &mean))
    wave_components_.push_back({c.omega, c.amplitude, c.phase * kDeg, c.heading * kDeg});
  if (wave_components_.empty()) fail(r, 0, "WaveKin 3: " + path + " has no wave component up to 0.5 Hz");
  const std::string start = name_ + ":" + std::to_string(r.line) + ": WaveKin 3";
  if (std::abs(mean) > 1e-9)
    warnings_.push_back(start + ": the record's mean, " + shortest(mean) + " m, is left out (MoorDyn shifts its mean "
                                                                          "water level by it)");
  warnings_.push_back(start + " imported as environment.waves type listed: the " + std::to_string(wave_components_.size()) +
                      " Fourier components up to 0.5 Hz of " + std::to_string(count) + " samples of " + path +
                      " every dtWave " + shortest(dt_wave_) + " s (what type elevation makes of a record), summed at "
                      "every node instead of interpolated on MoorDyn's grid (water_grid.txt, not read), "
                      "Wheeler-stretched, without a start-up ramp");
}

void DeckReader::readCurrents(const Row& r, int mode) {
  const std::string option = "Currents " + std::to_string(mode);
  std::string path;
  const std::string start = name_ + ":" + std::to_string(r.line) + ": " + option;
  auto at = [&](std::size_t n, const std::string& what) { sideFail(path, n + 1, option, r, what); };
  std::string note;
  if (mode == 1 || mode == 3) {
    // current_profile.txt: three heading lines, then rows z, ux [, uy [, uz]].
    const auto lines = sideFile(r, "current_profile.txt", option, 3, path);
    current_columns_ = {"z", "ux", "uy", "uz"};
    for (std::size_t n = 3; n < lines.size(); ++n) {
      const auto& v = lines[n];
      if (v.empty()) continue;
      if (v.size() < 2) at(n, "expected z [m] and ux [m/s], then optionally uy and uz [m/s]");
      current_rows_.push_back({v[0], v[1], v.size() > 2 ? v[2] : 0.0, v.size() > 3 ? v[3] : 0.0});
    }
    note = "the steady profile of " + path;
  } else if (mode == 2 || mode == 4) {
    // current_profile_dynamic.txt: four heading lines, the depths, one more line, then rows of
    // t and ux at each depth [, uy at each [, uz at each]].
    const auto lines = sideFile(r, "current_profile_dynamic.txt", option, 4, path);
    if (lines.size() < 7 || lines[4].empty()) fail(r, 0, option + ": " + path + " needs its depths on line 5 and rows from line 7");
    const std::vector<double>& z = lines[4];
    current_columns_ = {"z", "t", "ux", "uy", "uz"};
    for (std::size_t n = 6; n < lines.size(); ++n) {
      const auto& v = lines[n];
      if (v.empty()) continue;
      if (v.size() < z.size() + 1)
        at(n, "expected t [s] and ux at each of the " + std::to_string(z.size()) + " depths, then optionally uy and uz at each");
      for (std::size_t k = 0; k < z.size(); ++k)
        current_rows_.push_back({z[k], v[0], v[1 + k], v.size() >= 2 * z.size() + 1 ? v[1 + z.size() + k] : 0.0,
                                 v.size() >= 3 * z.size() + 1 ? v[1 + 2 * z.size() + k] : 0.0});
    }
    note = "the profile in time of " + path + ", held after its last time (MoorDyn starts it again from its first)";
  } else {
    // current_profile_4d.txt: the grid's sizes, its x, y, z and t values, then rows x, y, z, t,
    // ux, uy, uz.
    const auto lines = sideFile(r, "current_profile_4d.txt", option, 0, path);
    if (lines.size() < 6) fail(r, 0, option + ": " + path + " needs the grid's sizes and axes on lines 1-5, then rows");
    current_columns_ = {"x", "y", "z", "t", "ux", "uy", "uz"};
    for (std::size_t n = 5; n < lines.size(); ++n) {
      const auto& v = lines[n];
      if (v.empty()) continue;
      if (v.size() != 7) at(n, "expected 7 numbers: x, y, z [m], t [s], ux, uy, uz [m/s]");
      current_rows_.push_back(v);
    }
    note = "the grid of " + path + ", held after its last time (MoorDyn starts it again from its first; MoorDyn "
           "v2.7.1 also skips the file's line 6, its first row, which moorfarm reads)";
  }
  if (current_rows_.empty()) fail(r, 0, option + ": " + path + " has no rows");
  warnings_.push_back(start + " imported as environment.current_field: " + note +
                      ", multilinear between its points as MoorDyn's grid is");
}

void DeckReader::readSeafloor(const Row& r) {
  // SeafloorFile PATH: line 1 the grid's sizes nx, ny; line 2 its nx x values, line 3 its ny y
  // values; then rows x, y, z, the seabed's height at a grid point. MoorDyn opens PATH from
  // where it runs, which a deck's PATH assumes (MoorDyn's tests name 'Mooring/3D_seafloor/...'
  // from the folder above their decks), so PATH is looked for from the deck's folder and each
  // folder above it, then from the working folder, then by its file name beside the deck.
  const std::string given = r.fields[0].text, option = "SeafloorFile";
  const std::filesystem::path name(given), deck_dir = std::filesystem::absolute(base_dir_.empty() ? "." : base_dir_);
  std::vector<std::filesystem::path> candidates;
  for (std::filesystem::path d = deck_dir; !d.empty(); d = d.parent_path()) {
    candidates.push_back(d / name);
    if (d == d.parent_path()) break;
  }
  candidates.push_back(std::filesystem::absolute(name));
  candidates.push_back(deck_dir / name.filename());
  std::string file = given;
  for (const auto& c : candidates)
    if (std::filesystem::is_regular_file(c)) {
      file = c.lexically_normal().string();
      break;
    }
  std::string path;
  const auto lines = sideFile(r, file, option, 0, path);
  auto at = [&](std::size_t n, const std::string& what) { sideFail(path, n + 1, option, r, what); };
  if (lines.size() < 4 || lines[0].size() != 2)
    fail(r, 0, option + ": " + path + " needs the grid's sizes nx ny on line 1, its x and y values on lines 2 and 3, "
                                      "then rows x y z");
  const auto nx = static_cast<std::size_t>(lines[0][0]), ny = static_cast<std::size_t>(lines[0][1]);
  if (lines[1].size() != nx) at(1, "expected the " + std::to_string(nx) + " x values line 1 announces");
  if (lines[2].size() != ny) at(2, "expected the " + std::to_string(ny) + " y values line 1 announces");
  for (std::size_t n = 3; n < lines.size(); ++n) {
    const auto& v = lines[n];
    if (v.empty()) continue;
    if (v.size() != 3) at(n, "expected 3 numbers: x, y [m] and the seabed's height z [m]");
    seafloor_rows_.push_back(v);
  }
  // MoorDyn's waves take the grid's mean depth; so does the farm's depth here.
  double mean = 0.0;
  for (const auto& v : seafloor_rows_) mean += v[2];
  mean /= static_cast<double>(nx * ny);
  depth_value_ = -mean;
  warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": " + option + " imported as "
                      "environment.seabed.bathymetry, the rows of " + path + " (bilinear between them, held beyond, as "
                      "MoorDyn's), and environment.depth " + shortest(-mean) + " m, their mean depth (MoorDyn's "
                      "waves take it too), with environment.seabed.contact: vertical, MoorDyn's contact: the seabed "
                      "level under each node, so a slope holds a node without friction; moorfarm's own, normal, acts "
                      "along the slope's normal, and a node on a frictionless slope slides down it");
  if (wave_kin_row_ && wave_kin_row_->fields[0].text != "0" && wave_kin_row_->fields[0].text != "1")
    warnings_.push_back(name_ + ":" + std::to_string(r.line) + ": " + option + ": MoorDyn maps each water column, "
                        "from the seabed below it to the surface, onto the mean depth's column for its wave "
                        "kinematics; moorfarm's waves are those of environment.depth at every (x, y) (Wheeler-"
                        "stretched to the surface only): over a seabed away from the mean depth the two seas differ");
}

}  // namespace moorfarm::io::deck
