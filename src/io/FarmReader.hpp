#pragma once
// Reads a farm description (YAML) into a validated, template-expanded FarmSpec.
// Every key is documented in README.md ("Farm description reference").
#include <string>
#include <vector>

#include "system/FarmSpec.hpp"

namespace moorfarm::io {

/// Throws InputError naming file:line:column, the dotted key, the bad value and what is allowed.
/// `overrides` are "dotted.key=value" strings from --set, applied before validation; messages
/// about them name `origin` (the command line, or a batch job's case).
system::FarmSpec readFarm(const std::string& file, const std::vector<std::string>& overrides = {},
                          const std::string& origin = "command line");

}  // namespace moorfarm::io
