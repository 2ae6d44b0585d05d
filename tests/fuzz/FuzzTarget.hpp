#pragma once
// What every fuzz target shares. A target is the libFuzzer entry point
// LLVMFuzzerTestOneInput, linked either with libFuzzer (clang, -DMOORFARM_FUZZ=ON: coverage-
// guided, for the long runs of tests/fuzz/README.md) or with StandaloneMain.cpp (any compiler:
// the seeds, the kept regression inputs and a fixed number of deterministic mutations, the
// short run ctest does).
//
// The contract a reader must keep, for any bytes: return a result or throw InputError (exit 2,
// a message naming where). Anything else — another exception (exit 1), a crash, a hang — is a
// finding: the target aborts so that both drivers report it with the input that caused it.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace moorfarm::fuzz {

/// A scratch directory for this process, laid out so that the relative paths of the seeds
/// resolve: FILE is written at ROOT/x/NAME, and ROOT/farm, ROOT/configs and ROOT/tests name
/// the repository's folders (a farm's "../configs/oc4_chain.yaml", a job's "../farm/...").
/// Returns the path written.
std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/// Runs `read` on one input: InputError is an accepted answer; any other exception aborts
/// with its message (a finding).
template <class Read>
int guarded(Read&& read);

[[noreturn]] void finding(const char* what, const std::string& message);

}  // namespace moorfarm::fuzz

#include "core/Error.hpp"

template <class Read>
int moorfarm::fuzz::guarded(Read&& read) {
  try {
    read();
  } catch (const moorfarm::InputError&) {
    // the answer bad input must get (exit 2 from the command line)
  } catch (const std::exception& e) {
    finding("an exception other than InputError (the command line would exit 1)", e.what());
  } catch (...) {
    finding("a non-standard exception", "");
  }
  return 0;
}
