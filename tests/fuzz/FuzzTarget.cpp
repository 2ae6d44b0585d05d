#include "fuzz/FuzzTarget.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace moorfarm::fuzz {
namespace {

// Never destroyed: the exit handler that removes it runs after static destructors would.
const std::filesystem::path& scratch() {
  static const std::filesystem::path* root = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/moorfarm-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) finding("cannot make a scratch directory", pattern);
    const std::filesystem::path dir(pattern);
    std::filesystem::create_directory(dir / "x");
    for (const char* folder : {"farm", "configs", "tests", "jobs"})
      std::filesystem::create_directory_symlink(std::filesystem::path(MOORFARM_SOURCE_DIR) / folder, dir / folder);
    // Removed at exit, so that runs leave nothing behind (the symlinks, not their targets).
    std::atexit([] { std::error_code ignored; std::filesystem::remove_all(scratch(), ignored); });
    return new std::filesystem::path(dir);
  }();
  return *root;
}

}  // namespace

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path file = scratch() / "x" / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) finding("cannot write the input file", file.string());
  return file.string();
}

void finding(const char* what, const std::string& message) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", what, message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace moorfarm::fuzz
