// How the processes of one sweep talk: a single process (the default, no-op), or the
// ranks of an MPI job (src/mpi/mpi_communicator.hpp, built when MPI is found). The sweep
// runner asks only for these collective steps, so it does not depend on MPI.
#pragma once

#include <string>
#include <vector>

namespace crater {

class SweepCommunicator {
 public:
  virtual ~SweepCommunicator() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  /// Every rank waits here until all have arrived.
  virtual void barrier() {}
  /// Rank 0 receives every rank's strings (rank 0's first, then rank 1's, ...); the other
  /// ranks receive nothing.
  virtual std::vector<std::string> gatherToRoot(const std::vector<std::string>& mine) { return mine; }
  /// The largest of every rank's value, on every rank.
  virtual int maxOverRanks(int value) { return value; }
};

}  // namespace crater
