// The fuzz driver for builds without libFuzzer: the short, deterministic run in ctest.
//
//   fuzz_TARGET [--runs N] [--seed S] [--timeout SECONDS] [--max-len BYTES]
//               [--crash-dir DIR] SEED_FILE_OR_DIR...
//
// Runs every seed (files, or the files of directories, recursively) through the target, then
// N mutants: a seed changed by one to eight edits drawn from a stream seeded by S (bytes
// flipped, set, inserted, erased, repeated; YAML and number tokens inserted; a line of another
// seed spliced in), so a run is the same on every machine. Without coverage feedback it finds
// less than libFuzzer in the same time; it keeps the kept regression inputs and the reader's
// contract checked on every commit. A crash, an abort (the target's verdict on a wrong
// exception) or an input running longer than the timeout stops the run with exit code 1,
// after the input is written to DIR/finding-<hash> to be kept as a regression input.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "fuzz/FuzzTarget.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// The input being run, for the signal handler (only async-signal-safe calls there).
const Bytes* g_current = nullptr;
std::string g_crash_dir = ".";
char g_crash_path[4096] = {0};

void saveCurrent(const char* why) {
  (void)!write(2, why, std::strlen(why));
  if (g_current == nullptr) return;
  const int fd = open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    (void)!write(fd, g_current->data(), g_current->size());
    close(fd);
    (void)!write(2, " input written to ", 18);
    (void)!write(2, g_crash_path, std::strlen(g_crash_path));
  }
  (void)!write(2, "\n", 1);
}

void onSignal(int sig) {
  if (sig == SIGALRM) {
    saveCurrent("fuzz finding: an input ran longer than the timeout (a hang);");
    _exit(1);
  }
  saveCurrent("fuzz finding: a crash or an abort;");
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::uint64_t fnv1a(const Bytes& b) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::uint8_t c : b) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

void run(const Bytes& input, unsigned timeout) {
  g_current = &input;
  std::snprintf(g_crash_path, sizeof g_crash_path, "%s/finding-%016llx", g_crash_dir.c_str(),
                static_cast<unsigned long long>(fnv1a(input)));
  alarm(timeout);
  LLVMFuzzerTestOneInput(input.data(), input.size());
  alarm(0);
  g_current = nullptr;
}

// Tokens that reach the readers' edges: YAML structure, anchors and tags, numbers at and past
// the limits of double and int, special floats, and the separators of dotted keys and tables.
const std::vector<std::string> kTokens = {
    ": ", "- ", "[", "]", "{", "}", ", ", ",,", "\n", "\n  ", "  ", "#", "'", "\"", "~", "&a ", "*a", "<<: ",
    "!!str ", "!!int ", "---\n", "...\n", "|\n", ">\n", "0", "-1", "1e308", "1e309", "-1e308", "1e-320",
    "4.9e-324", "2147483647", "2147483648", "-2147483649", "99999999999999999999", "nan", ".nan", "inf", ".inf",
    "-.inf", "0x10", "1_000", "true", "null", "", "..", "/", "/dev/zero", "/proc/self/mem", ".", "*", "?", "%",
    "\t", "\r\n", "\xff", "\xef\xbb\xbf", "0.0", "1e-300", "100000", "1e10"};

Bytes mutate(const Bytes& seed, const std::vector<Bytes>& corpus, std::mt19937_64& rng, std::size_t max_len) {
  Bytes b = seed;
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = pick(b.size() + 1);
    switch (rng() % 8) {
      case 0:  // flip a bit
        if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        break;
      case 1:  // set a byte
        if (!b.empty()) b[pick(b.size())] = static_cast<std::uint8_t>(rng());
        break;
      case 2: {  // insert random bytes
        const std::size_t n = 1 + pick(8);
        for (std::size_t i = 0; i < n; ++i) b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng()));
        break;
      }
      case 3: {  // erase a span
        if (at < b.size()) {
          const std::size_t n = 1 + pick(std::min<std::size_t>(64, b.size() - at));
          b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
        }
        break;
      }
      case 4: {  // repeat a span
        if (at < b.size()) {
          const std::size_t n = 1 + pick(std::min<std::size_t>(256, b.size() - at));
          const Bytes span(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
          b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), span.begin(), span.end());
        }
        break;
      }
      case 5:
      case 6: {  // insert a token, or replace the number at `at` with one
        const std::string& t = kTokens[pick(kTokens.size())];
        std::size_t end = at;
        while (end < b.size() && (std::isdigit(b[end]) != 0 || b[end] == '.' || b[end] == 'e' || b[end] == '-')) ++end;
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(end));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), t.begin(), t.end());
        break;
      }
      default: {  // splice in a line of another seed
        const Bytes& other = corpus[pick(corpus.size())];
        if (other.empty()) break;
        std::size_t from = pick(other.size());
        while (from > 0 && other[from - 1] != '\n') --from;
        std::size_t to = from;
        while (to < other.size() && other[to] != '\n') ++to;
        if (to < other.size()) ++to;
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), other.begin() + static_cast<std::ptrdiff_t>(from),
                 other.begin() + static_cast<std::ptrdiff_t>(to));
        break;
      }
    }
    if (b.size() > max_len) b.resize(max_len);
  }
  return b;
}

Bytes readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "fuzz driver: %s\nusage: fuzz_TARGET [--runs N] [--seed S] [--timeout SECONDS] [--max-len BYTES] "
               "[--crash-dir DIR] SEED_FILE_OR_DIR...\n",
               why);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 1000;
  std::uint64_t seed = 1;
  unsigned timeout = 10;
  std::size_t max_len = 1 << 16;
  std::vector<std::filesystem::path> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("a value is missing after " + a).c_str());
      return argv[++i];
    };
    try {
      if (a == "--runs") runs = std::stol(value());
      else if (a == "--seed") seed = std::stoull(value());
      else if (a == "--timeout") timeout = static_cast<unsigned>(std::stoul(value()));
      else if (a == "--max-len") max_len = std::stoul(value());
      else if (a == "--crash-dir") g_crash_dir = value();
      else if (a.rfind("--", 0) == 0) usage(("unknown option " + a).c_str());
      else seeds.emplace_back(a);
    } catch (const std::logic_error&) {
      usage(("not a number after " + a).c_str());
    }
  }
  std::vector<Bytes> corpus;
  for (const auto& s : seeds) {
    if (std::filesystem::is_directory(s)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(s))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());  // the same order on every file system
      for (const auto& f : files) corpus.push_back(readAll(f));
    } else if (std::filesystem::is_regular_file(s)) {
      corpus.push_back(readAll(s));
    } else {
      usage(("no such seed file or directory: " + s.string()).c_str());
    }
  }
  if (corpus.empty()) usage("no seeds given");
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL, SIGALRM}) std::signal(sig, onSignal);

  const auto start = std::chrono::steady_clock::now();
  for (const Bytes& input : corpus) run(input, timeout);
  std::mt19937_64 rng(seed);
  for (long r = 0; r < runs; ++r) {
    const Bytes input = mutate(corpus[static_cast<std::size_t>(rng() % corpus.size())], corpus, rng, max_len);
    run(input, timeout);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fuzz: %zu seeds and %ld mutants (seed %llu) in %.1f s, %.0f per second: no finding\n", corpus.size(), runs,
              static_cast<unsigned long long>(seed), seconds, static_cast<double>(corpus.size() + static_cast<std::size_t>(runs)) / seconds);
  return 0;
}
