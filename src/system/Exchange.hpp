#pragma once
// What a System distributed over ranks needs from the others, without knowing how it travels
// (parallel/ implements it with MPI; this layer does no MPI). One rank alone uses Exchange
// itself: nothing to send, reductions over one value.
//
// Every rank holds the whole farm's topology and parameters but integrates only the objects it
// owns (Ownership). Within an evaluation the System calls, in this order:
//   kinematics()    owners of points that lines on other ranks hang from send their r, v
//   endLoads()      owners of lines send the end loads of ends whose point another rank owns
//   accelerations() owners of those points send their accelerations back (for end forces)
// and around failures and the static solve it asks for reductions whose results every rank
// gets identically, independent of the partition.
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace moorfarm::model {
struct EndLoad;
}

namespace moorfarm::system {

class System;

/// Which rank integrates each object (FarmSpec order). Empty vectors: this rank owns all.
struct Ownership {
  int rank = 0;
  std::vector<int> line_rank, point_rank, body_rank, rod_rank;
};

class Exchange {
 public:
  virtual ~Exchange() = default;
  /// Called first in every evaluation: post the receives of the phases to come.
  virtual void post(System&) {}
  virtual void kinematics(System&) {}
  virtual void endLoads(System&) {}
  virtual void accelerations(System&) {}
  /// The topology changed (a failure): work out again who sends what to whom.
  virtual void rebuild(const System&) {}

  /// Logical OR of every rank's flags, element by element.
  virtual void anyOf(std::vector<char>& flags) { (void)flags; }
  /// Element-wise sum where exactly one rank (the owner) holds each value and the others 0:
  /// every rank gets the owner's value bit for bit.
  virtual void fromOwners(std::vector<double>& values) { (void)values; }
  virtual double maxOf(double v) { return v; }
  virtual int minOf(int v) { return v; }
  /// The sum of values keyed by global object order, added in key order whatever the
  /// partition (keys unique across ranks).
  virtual double orderedSum(const std::vector<long long>& keys, const std::vector<double>& values);
  /// The message of the lowest rank that has one (others pass ""), on every rank.
  virtual std::string firstMessage(const std::string& mine) { return mine; }

 protected:
  // What an exchange writes into a system: the state of objects another rank integrates
  // (System's ghost setters are private to it and to this class).
  static void setGhostKinematics(System& s, int p, const Vec3& r, const Vec3& v);
  static void setGhostAxis(System& s, int p, const Vec3& axis);
  static void setGhostAcceleration(System& s, int p, const Vec3& a);
  static void setGhostEndLoad(System& s, int line, bool end_b, const model::EndLoad& e);
};

}  // namespace moorfarm::system
