#pragma once
// The Exchange of a System spread over the ranks of a communicator: only neighbouring ranks
// (those sharing a line) talk, with one non-blocking message per neighbour and phase; every
// rank works out the same plan from the topology it holds, so no plan is ever negotiated.
// Reductions produce the same bits on every rank and for every partition: logical OR, max,
// min, a value from its one owner, and sums taken in global object order.
#include <mpi.h>

#include <vector>

#include "system/Exchange.hpp"

namespace moorfarm::parallel {

class MpiExchange final : public system::Exchange {
 public:
  explicit MpiExchange(MPI_Comm comm);

  void rebuild(const system::System& sys) override;
  void post(system::System& sys) override;
  void kinematics(system::System& sys) override;
  void endLoads(system::System& sys) override;
  void accelerations(system::System& sys) override;

  void anyOf(std::vector<char>& flags) override;
  void fromOwners(std::vector<double>& values) override;
  double maxOf(double v) override;
  int minOf(int v) override;
  double orderedSum(const std::vector<long long>& keys, const std::vector<double>& values) override;
  std::string firstMessage(const std::string& mine) override;

  /// Traffic of one evaluation (all three phases) from this rank: messages and bytes.
  long messagesPerEvaluation() const;
  long bytesPerEvaluation() const;
  /// Time spent in the exchange's point-to-point phases so far [s].
  double secondsExchanging() const { return seconds_; }

 private:
  struct EndRef {
    int line;
    bool end_b;
  };
  struct Peer {
    int rank;
    // Kinematics and accelerations go from a point's owner to the owners of its lines; end
    // loads from a line's owner to the owner of the point it hangs from. Both sides list the
    // same items in the same (index) order.
    std::vector<int> send_points, recv_points;
    std::vector<EndRef> send_ends, recv_ends;
    std::vector<double> out;
    std::vector<double> in[3];  // per phase: kinematics, end loads, accelerations
  };
  /// Post every peer's receive of `phase` (if not posted already at the start of the
  /// evaluation).
  void postReceives(int phase);
  /// Send every peer's `out` for `phase` and wait for its receives and sends.
  void transfer(int phase);

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::vector<Peer> peers_;
  std::vector<MPI_Request> recv_requests_[3], send_requests_;
  bool posted_[3] = {false, false, false};
  std::vector<int> counts_, displs_;  // orderedSum's scratch
  std::vector<double> pairs_out_, pairs_in_, all_values_;
  std::vector<long long> all_keys_;
  double seconds_ = 0.0;
};

}  // namespace moorfarm::parallel
