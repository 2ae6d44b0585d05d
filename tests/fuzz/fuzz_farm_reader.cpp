// Fuzz target: the farm reader (moorfarm check/run FARM.yaml), seeded from farm/ and configs/.
// The input is a farm file; its includes resolve as they would beside farm/.
#include "fuzz/FuzzTarget.hpp"
#include "io/FarmReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = moorfarm::fuzz::writeInput(data, size, "farm.yaml");
  return moorfarm::fuzz::guarded([&] { moorfarm::io::readFarm(file); });
}
