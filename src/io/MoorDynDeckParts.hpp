#pragma once
// The MoorDyn v2 deck importer's internal parts (io/MoorDynDeck.hpp is its interface): the deck
// as rows of fields, what it describes as checked definitions, and the reader that turns one
// into the other. MoorDynDeck.cpp splits a deck into its sections and reads fields;
// MoorDynDeckSections.cpp checks each section's rows into definitions; MoorDynDeckYaml.cpp
// writes what the deck describes as a farm file.
#include <initializer_list>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/Error.hpp"
#include "io/MoorDynDeck.hpp"

namespace moorfarm::io::deck {

// ---------------------------------------------------------------------------------------------
// The deck as rows of fields, each field with its column, grouped by section.

struct Token {
  std::string text;
  int col = 1;  ///< 1-based column of its first character
};

struct Row {
  int line = 0;  ///< 1-based line in the deck
  std::vector<Token> fields;
  int end_col = 1;  ///< the column after the last field (where a missing one would be)
};

enum class Sec { LineTypes, RodTypes, Bodies, Rods, Points, Lines, Failure, SyropeIC, Options, Outputs };

struct SectionKind {
  Sec sec;
  const char* title;                ///< how messages name it
  std::vector<const char*> names;   ///< headings MoorDyn accepts for it (upper case)
  bool table;                       ///< two lines of column names and units follow the heading
  const char* columns;              ///< for messages about the field count
};

/// The sections of the format: their headings, titles and columns.
const std::vector<SectionKind>& sectionKinds();

/// Fields of one line: separated by spaces or tabs, `#` to the end of the line a comment.
Row splitRow(const std::string& text, int line);
/// The shortest decimal text that reads back as `v`.
std::string shortest(double v);
std::string upper(std::string s);
std::string lower(std::string s);

// ---------------------------------------------------------------------------------------------
// What the deck describes, checked, before any YAML is written.

struct Curve {  ///< a number, or a table read from a file
  std::string number;                        ///< the deck's text, when a number
  std::vector<std::pair<double, double>> rows;  ///< x, y when a table
};

struct LineTypeDef {
  std::string name;
  std::string d, w, EI, Cd, Ca, CdAx, CaAx;
  Curve EA, BA;
  /// Viscoelastic (EA 'static|dynamic' or 'static|alphaMBL|beta', BA 'static|dynamic'):
  /// EA_dynamic, EA_dynamic_slope and BA_dynamic in moorfarm's terms (empty: elastic).
  std::string ea_dynamic, ea_slope, ba_dynamic;
  /// A Syrope rope (EA 'SYROPE:file|alphaMBL|beta'): its working curve's shape (moorfarm's
  /// name; empty: none), the key k1 is written as (unloaded_fraction or stiffness), k1, k2.
  std::string wc_shape, wc_k1_key, wc_k1, wc_k2;
  /// VIV (a lift coefficient Cl != 0): Cl, dF and cF (empty: moorfarm's defaults, MoorDyn's).
  std::string viv_cl, viv_df, viv_cf;
};

struct RodTypeDef {
  std::string name, d, w, Cd, Ca, CdEnd, CaEnd;
};

struct BodyDef {
  enum Kind { kFree, kFixed, kCoupled, kCoupledPinned } kind = kFree;
  std::string pos[3], rot[3], mass, volume;
  std::string cg[3] = {"0", "0", "0"}, inertia[3];
  std::string CdA[6], Ca[3];
};

struct RodDef {
  enum Kind { kFixed, kFree, kPinned, kBody, kBodyPinned, kCoupled, kCoupledPinned } kind = kFixed;
  std::string type;
  int body = 0;
  std::string ends[6];
  std::string segments;
};

struct PointDef {
  enum Kind { kFixed, kFree, kCoupled, kBody } kind = kFixed;
  int body = 0;
  std::string pos[3], mass, volume, CdA, Ca;
};

struct LineDef {
  std::string type, length, segments;
  std::string end[2];  ///< moorfarm point names
  std::string tmax0, tmean0;  ///< a Syrope rope's history (SYROPE IC); empty: none
};

struct FailureDef {
  std::string point;
  std::vector<std::string> lines;
  std::string time, tension;  ///< empty when the deck gives 0 (not used)
};

class DeckReader {
 public:
  DeckReader(std::string name, std::string base_dir) : name_(std::move(name)), base_dir_(std::move(base_dir)) {}

  DeckImport read(const std::string& text);

 private:
  [[noreturn]] void fail(int line, int col, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
  }
  [[noreturn]] void fail(const Row& r, std::size_t field, const std::string& what) const {
    fail(r.line, field < r.fields.size() ? r.fields[field].col : r.end_col, what);
  }

  void splitSections(const std::string& text);
  const std::vector<Row>& rows(Sec s) const {
    static const std::vector<Row> none;
    const auto it = rows_.find(s);
    return it == rows_.end() ? none : it->second;
  }
  const char* title(Sec s) const {
    for (const auto& k : sectionKinds())
      if (k.sec == s) return k.title;
    return "";
  }
  void expectFields(const Row& r, Sec s, std::initializer_list<std::size_t> allowed) const;
  std::string number(const Row& r, std::size_t i, const char* column, bool non_negative = false) const;
  std::string count(const Row& r, std::size_t i, const char* column, int lowest = 1) const;
  void expectId(const Row& r, std::size_t id_so_far, const char* what) const;
  /// The rows of a section of numbered objects (bodies, rods, points, lines, failures), each
  /// checked to have one of the `allowed` field counts and the ID 1, 2, 3, ... of its place.
  const std::vector<Row>& numberedRows(Sec s, std::initializer_list<std::size_t> allowed, const char* what) const;
  /// The rows of a section of named types (line and rod types), each checked to have one of
  /// the `allowed` field counts and a name (its first field) no row before it has.
  const std::vector<Row>& namedRows(Sec s, std::initializer_list<std::size_t> allowed, const char* what) const;
  std::string objectName(const Row& r, std::size_t i, const char* what) const;
  Curve curve(const Row& r, std::size_t i, const char* column) const;
  /// A table file named `file` (relative to the deck's folder) for field i of row r.
  Curve tableFile(const Row& r, std::size_t i, const char* column, const std::string& file) const;
  std::vector<std::string> barList(const Row& r, std::size_t i, const char* column,
                                   std::initializer_list<std::size_t> counts) const;
  std::string pointRef(const Row& r, std::size_t i, const char* column, bool point_prefix) const;

  void readLineTypes();
  void readRodTypes();
  void readBodies();
  void readRods();
  void readPoints();
  void readLines();
  void readFailures();
  void readSyropeIC();
  /// A Syrope rope's EA 'SYROPE:file|alphaMBL|beta' and BA into t.
  void readSyrope(const Row& r, LineTypeDef& t);
  void readOptions();
  void readOutputs();
  std::string emit() const;

  std::string name_, base_dir_;
  std::map<Sec, std::vector<Row>> rows_;
  std::map<Sec, int> heading_line_;
  std::vector<std::string> front_matter_;
  int last_line_ = 0;

  std::vector<LineTypeDef> line_types_;
  std::vector<RodTypeDef> rod_types_;
  std::vector<BodyDef> bodies_;
  std::vector<RodDef> rods_;
  std::vector<PointDef> points_;
  std::vector<LineDef> lines_;
  std::vector<FailureDef> failures_;
  std::vector<std::string> warnings_;
  bool node_outputs_ = false;
  bool no_statics_ = false;  // TmaxIC 0

  // Options, in moorfarm's terms.
  /// fric_damp_: MoorDyn's FricDamp (its default 200 N s/m), the friction's slope below full sliding.
  std::string depth_, rho_ = "1025", g_ = "9.80665", kbot_ = "3.0e6", cbot_ = "3.0e5", friction_ = "0", fric_damp_ = "200",
              scheme_ = "rk2", dt_, dt_out_;
  std::optional<double> cfl_;
  /// A local-timestep scheme (LEuler, LAB2-4): the deck's dtM and CFL are its stiffest line's
  /// step only; moorfarm takes its own stable step instead.
  bool local_steps_ = false;
  /// WaveKin 2, 3, 7: the deck folder's wave files as moorfarm's listed components, each row
  /// omega [rad/s], amplitude [m], phase [deg], heading [deg] (empty: still water).
  std::vector<std::array<double, 4>> wave_components_;
  /// Currents 1-5: the deck folder's current file as environment.current_field: its column
  /// names (of x, y, z, t, ux, uy, uz) and rows.
  std::vector<std::string> current_columns_;
  std::vector<std::vector<double>> current_rows_;
  // The water kinematics' options (io/MoorDynDeckWater.cpp), read once OPTIONS is (dtWave may
  // follow WaveKin).
  std::optional<Row> wave_kin_row_, currents_row_, seafloor_row_;
  /// SeafloorFile: the seabed's rows x, y, z as environment.seabed.bathymetry (empty: level).
  std::vector<std::vector<double>> seafloor_rows_;
  void readSeafloor(const Row& r);
  double dt_wave_ = 0.25;  ///< MoorDyn's default dtWave [s]
  void readWaterKinematics();
  void readWaveFrequencies(const Row& r, int mode);
  void readWaveElevation(const Row& r);
  void readCurrents(const Row& r, int mode);
  /// The numbers of a file beside the deck, a vector a line (empty for a blank one), named in
  /// messages with the deck row that reads it.
  std::vector<std::vector<double>> sideFile(const Row& r, const std::string& file, const std::string& option,
                                            std::size_t skip, std::string& path) const;
  /// "PATH:LINE: what (OPTION, DECK:ROW)": an error in a file beside the deck (line 1-based).
  [[noreturn]] void sideFail(const std::string& path, std::size_t line, const std::string& option, const Row& r,
                             const std::string& what) const {
    throw InputError(path + ":" + std::to_string(line) + ": " + what + " (" + option + ", " + name_ + ":" +
                     std::to_string(r.line) + ")");
  }
  double depth_value_ = 0.0;
};

}  // namespace moorfarm::io::deck
