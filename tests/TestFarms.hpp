#pragma once
// Small scenes built in code for the tests, and helpers to write YAML files on the fly.
#include <string>

#include "system/FarmSpec.hpp"

namespace moorfarm::testfarms {

/// Path of a file under the build's test tmp folder, unique to the running test.
std::string tmpPath(const std::string& name);
/// Write `text` to tmpPath(name) and return the path.
std::string writeTmp(const std::string& name, const std::string& text);
/// A path inside the source tree (farm/, configs/ ...).
std::string sourcePath(const std::string& rel);

/// The OC4-DeepCwind mooring of OpenFAST's r-test decks (the OC4-DeepCwind definition, NREL/TP-5000-60601), platform fixed at the origin, no friction.
system::FarmSpec oc4Spec(int segments = 20);

/// A line in air without gravity between two fixed points `span` apart along x.
system::FarmSpec tautLineSpec(double length, double span, int segments, double EA, double w);

}  // namespace moorfarm::testfarms
