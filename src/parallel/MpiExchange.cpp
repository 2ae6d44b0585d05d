#include "parallel/MpiExchange.hpp"

#include <algorithm>
#include <climits>
#include <map>
#include <numeric>
#include <set>

#include "system/System.hpp"

namespace moorfarm::parallel {

namespace {
constexpr int kTags[3] = {101, 102, 103};  // kinematics, end loads, accelerations
constexpr int kKinematics = 0, kEndLoads = 1, kAccelerations = 2;
constexpr int kEndLoadSize = 11;  // force 3, mass_iso, mass_axial, tangent 3, moment 3
constexpr int kKinematicsSize = 9;  // position 3, velocity 3, a rod end's axis 3 (else zero)
}  // namespace

MpiExchange::MpiExchange(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

void MpiExchange::rebuild(const system::System& sys) {
  // From the topology every rank holds: who needs which point's motion, who needs which end load.
  std::map<int, Peer> peers;
  auto peer = [&](int r) -> Peer& {
    Peer& p = peers[r];
    p.rank = r;
    return p;
  };
  const int np = static_cast<int>(sys.points().size());
  for (int p = 0; p < np; ++p) {
    if (sys.points()[p].dormant) continue;
    const int owner = sys.pointOwner(p);
    // Consumers: owners of lines at p, other than p's owner, each once (in rank order).
    std::set<int> consumers;
    for (const auto& at : sys.attachments(p)) {
      const int q = sys.lineOwner(at.line);
      if (q != owner) consumers.insert(q);
      // End loads travel from the line's owner to the point's, for every kind of point: the
      // owner sums them (free, body and rod points) or reports them (anchors, fairleads).
      if (q != owner) {
        if (q == rank_) peer(owner).send_ends.push_back({at.line, at.end_b});
        if (owner == rank_) peer(q).recv_ends.push_back({at.line, at.end_b});
      }
    }
    if (!sys.pointIsIntegrated(p)) continue;  // fixed and coupled points: every rank computes them
    for (int q : consumers) {
      if (owner == rank_) peer(q).send_points.push_back(p);
      if (q == rank_) peer(owner).recv_points.push_back(p);
    }
  }
  peers_.clear();
  for (auto& [r, p] : peers) {
    // Items were collected point by point (index order); end loads sorted by line and end so
    // both sides agree whatever the order of the attachment lists.
    auto byLine = [](const EndRef& a, const EndRef& b) { return a.line != b.line ? a.line < b.line : (!a.end_b && b.end_b); };
    std::sort(p.send_ends.begin(), p.send_ends.end(), byLine);
    std::sort(p.recv_ends.begin(), p.recv_ends.end(), byLine);
    peers_.push_back(std::move(p));
  }
  for (Peer& p : peers_) {
    p.in[kKinematics].resize(kKinematicsSize * p.recv_points.size());
    p.in[kEndLoads].resize(kEndLoadSize * p.recv_ends.size());
    p.in[kAccelerations].resize(3 * p.recv_points.size());
  }
}

void MpiExchange::post(system::System&) {
  // At the start of an evaluation: every receive of its three phases is waiting before any
  // neighbour sends.
  for (int ph = 0; ph < 3; ++ph) postReceives(ph);
}

void MpiExchange::postReceives(int phase) {
  if (posted_[phase]) return;
  recv_requests_[phase].clear();
  for (Peer& p : peers_) {
    std::vector<double>& in = p.in[phase];
    if (in.empty()) continue;
    recv_requests_[phase].emplace_back();
    MPI_Irecv(in.data(), static_cast<int>(in.size()), MPI_DOUBLE, p.rank, kTags[phase], comm_, &recv_requests_[phase].back());
  }
  posted_[phase] = true;
}

void MpiExchange::transfer(int phase) {
  const double t0 = MPI_Wtime();
  postReceives(phase);
  send_requests_.clear();
  for (Peer& p : peers_) {
    if (p.out.empty()) continue;
    send_requests_.emplace_back();
    MPI_Isend(p.out.data(), static_cast<int>(p.out.size()), MPI_DOUBLE, p.rank, kTags[phase], comm_, &send_requests_.back());
  }
  MPI_Waitall(static_cast<int>(recv_requests_[phase].size()), recv_requests_[phase].data(), MPI_STATUSES_IGNORE);
  MPI_Waitall(static_cast<int>(send_requests_.size()), send_requests_.data(), MPI_STATUSES_IGNORE);
  posted_[phase] = false;
  seconds_ += MPI_Wtime() - t0;
}

void MpiExchange::kinematics(system::System& sys) {
  for (Peer& p : peers_) {
    p.out.clear();
    for (int q : p.send_points) {
      const Vec3& r = sys.pointPosition(q);
      const Vec3& v = sys.pointVelocity(q);
      const Vec3& u = sys.pointAxis(q);
      p.out.insert(p.out.end(), {r.x(), r.y(), r.z(), v.x(), v.y(), v.z(), u.x(), u.y(), u.z()});
    }
  }
  transfer(kKinematics);
  for (Peer& p : peers_)
    for (std::size_t i = 0; i < p.recv_points.size(); ++i) {
      const double* d = p.in[kKinematics].data() + kKinematicsSize * i;
      setGhostKinematics(sys, p.recv_points[i], Vec3(d[0], d[1], d[2]), Vec3(d[3], d[4], d[5]));
      setGhostAxis(sys, p.recv_points[i], Vec3(d[6], d[7], d[8]));
    }
}

void MpiExchange::endLoads(system::System& sys) {
  for (Peer& p : peers_) {
    p.out.clear();
    for (const EndRef& e : p.send_ends) {
      const model::EndLoad& l = e.end_b ? sys.lines()[e.line].endB() : sys.lines()[e.line].endA();
      p.out.insert(p.out.end(), {l.force.x(), l.force.y(), l.force.z(), l.mass_iso, l.mass_axial, l.tangent.x(),
                                 l.tangent.y(), l.tangent.z(), l.moment.x(), l.moment.y(), l.moment.z()});
    }
  }
  transfer(kEndLoads);
  for (Peer& p : peers_)
    for (std::size_t i = 0; i < p.recv_ends.size(); ++i) {
      const double* d = p.in[kEndLoads].data() + kEndLoadSize * i;
      model::EndLoad l;
      l.force = Vec3(d[0], d[1], d[2]);
      l.mass_iso = d[3];
      l.mass_axial = d[4];
      l.tangent = Vec3(d[5], d[6], d[7]);
      l.moment = Vec3(d[8], d[9], d[10]);
      setGhostEndLoad(sys, p.recv_ends[i].line, p.recv_ends[i].end_b, l);
    }
}

void MpiExchange::accelerations(system::System& sys) {
  for (Peer& p : peers_) {
    p.out.clear();
    for (int q : p.send_points) {
      const Vec3& a = sys.pointAcceleration(q);
      p.out.insert(p.out.end(), {a.x(), a.y(), a.z()});
    }
  }
  transfer(kAccelerations);
  for (Peer& p : peers_)
    for (std::size_t i = 0; i < p.recv_points.size(); ++i) {
      const double* d = p.in[kAccelerations].data() + 3 * i;
      setGhostAcceleration(sys, p.recv_points[i], Vec3(d[0], d[1], d[2]));
    }
}

void MpiExchange::anyOf(std::vector<char>& flags) {
  std::vector<unsigned char> f(flags.begin(), flags.end());
  MPI_Allreduce(MPI_IN_PLACE, f.data(), static_cast<int>(f.size()), MPI_UNSIGNED_CHAR, MPI_BOR, comm_);
  for (std::size_t i = 0; i < f.size(); ++i) flags[i] = f[i] != 0;
}

void MpiExchange::fromOwners(std::vector<double>& values) {
  // x + 0 + 0 ... is x exactly: the owner's value arrives unchanged on every rank.
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

double MpiExchange::maxOf(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return v;
}

int MpiExchange::minOf(int v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, comm_);
  return v;
}

double MpiExchange::orderedSum(const std::vector<long long>& keys, const std::vector<double>& values) {
  // Gather every rank's (key, value) pairs and add them in key order: the same sum, to the
  // bit, on every rank and for every partition. Keys travel as doubles (exact below 2^53).
  const int mine = static_cast<int>(2 * keys.size());
  counts_.resize(size_);
  displs_.assign(size_, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts_.data(), 1, MPI_INT, comm_);
  for (int r = 1; r < size_; ++r) displs_[r] = displs_[r - 1] + counts_[r - 1];
  pairs_out_.resize(mine);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    pairs_out_[2 * i] = static_cast<double>(keys[i]);
    pairs_out_[2 * i + 1] = values[i];
  }
  pairs_in_.resize(displs_.back() + counts_.back());
  MPI_Allgatherv(pairs_out_.data(), mine, MPI_DOUBLE, pairs_in_.data(), counts_.data(), displs_.data(), MPI_DOUBLE,
                 comm_);
  const std::size_t n = pairs_in_.size() / 2;
  all_keys_.resize(n);
  all_values_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    all_keys_[i] = static_cast<long long>(pairs_in_[2 * i]);
    all_values_[i] = pairs_in_[2 * i + 1];
  }
  return Exchange::orderedSum(all_keys_, all_values_);
}

std::string MpiExchange::firstMessage(const std::string& mine) {
  int who = mine.empty() ? INT_MAX : rank_;
  MPI_Allreduce(MPI_IN_PLACE, &who, 1, MPI_INT, MPI_MIN, comm_);
  if (who == INT_MAX) return "";
  int length = static_cast<int>(mine.size());
  MPI_Bcast(&length, 1, MPI_INT, who, comm_);
  std::string out = rank_ == who ? mine : std::string(length, '\0');
  MPI_Bcast(out.data(), length, MPI_CHAR, who, comm_);
  return out;
}

long MpiExchange::messagesPerEvaluation() const {
  long n = 0;
  for (const Peer& p : peers_) n += 2 * !p.send_points.empty() + !p.send_ends.empty();
  return n;
}

long MpiExchange::bytesPerEvaluation() const {
  long n = 0;
  for (const Peer& p : peers_) n += 8 * (9 * p.send_points.size() + kEndLoadSize * p.send_ends.size());
  return n;
}

}  // namespace moorfarm::parallel
