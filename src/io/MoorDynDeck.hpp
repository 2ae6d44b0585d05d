#pragma once
// MoorDyn v2 input decks (the plain-text format of MoorDyn-C and MoorDyn-F) read into the
// equivalent moorfarm farm description, so a deck can be imported once (`moorfarm
// import-moordyn DECK -o FARM.yaml`) or run as it is (`moorfarm run DECK`).
//
// The deck is read strictly: every row is checked for its field count, every number and word,
// every reference to a line type, rod type, point, rod end or body; a feature moorfarm does not
// model is an error naming it, never dropped. Messages name the deck, the line and the column:
// "deck.dat:14:23: LINES: AttachB '9': there is no point 9 (points are 1 to 6)".
// The mapping is documented in farm/README.md ("MoorDyn decks").
#include <string>
#include <vector>

namespace moorfarm::io {

struct DeckImport {
  std::string yaml;                   ///< the farm description (self-contained: tables inlined)
  std::vector<std::string> warnings;  ///< deck options skipped because they cannot change the result
};

/// Reads the deck at `path` (tables given as file names are read relative to it). Throws
/// InputError naming file, line, column and what is allowed.
DeckImport importMoorDyn(const std::string& path);

/// The same from the deck's text; `name` is what messages call it and `base_dir` where tables
/// given as file names are looked for.
DeckImport importMoorDynText(const std::string& text, const std::string& name, const std::string& base_dir);

/// True when `path` names a MoorDyn deck rather than a farm description: anything that does
/// not end in .yaml or .yml (decks are usually .dat, .txt or .in).
bool isMoorDynDeck(const std::string& path);

}  // namespace moorfarm::io
