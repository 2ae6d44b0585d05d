#pragma once
// The error channels users see: each names what was wrong, where, and what is allowed. Internal invariants use assert().
#include <stdexcept>
#include <string>

namespace moorfarm {

/// Bad input: the message names file:line:column, the dotted key, the bad value and what is allowed.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A run that diverged: names the object, node, simulated time and a time step to try instead.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& message, std::string object, int node, double time,
                 double suggested_dt)
      : std::runtime_error(message),
        object_(std::move(object)),
        node_(node),
        time_(time),
        suggested_dt_(suggested_dt) {}
  const std::string& object() const { return object_; }
  int node() const { return node_; }
  double time() const { return time_; }
  double suggestedDt() const { return suggested_dt_; }

 private:
  std::string object_;
  int node_;
  double time_;
  double suggested_dt_;
};

/// A result could not be written: the message names the file and what the write ran into (no
/// space, a size limit, a read-only or removed file). Exit code 4.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace moorfarm
