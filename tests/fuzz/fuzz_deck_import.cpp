// Fuzz target: the MoorDyn deck importer (moorfarm import-moordyn / run DECK), seeded from
// tests/decks/. What it imports is read back as a farm, as `run DECK` does: a deck the
// importer accepts must give a farm description the reader accepts or refuses clearly.
#include "fuzz/FuzzTarget.hpp"
#include "io/FarmReader.hpp"
#include "io/MoorDynDeck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string deck = moorfarm::fuzz::writeInput(data, size, "deck.dat");
  return moorfarm::fuzz::guarded([&] {
    const moorfarm::io::DeckImport imported = moorfarm::io::importMoorDyn(deck);
    const auto& yaml = imported.yaml;
    const std::string farm = moorfarm::fuzz::writeInput(reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size(), "deck.yaml");
    moorfarm::io::readFarm(farm);
  });
}
