// The sweep's collective steps over MPI (OpenMPI): MPI_Barrier, MPI_Gatherv of the table
// rows to rank 0, MPI_Allreduce of the exit codes. Built only when CMake finds MPI.
#pragma once

#include "sweep/sweep_communicator.hpp"

namespace crater {

/// True when this process was started by mpirun/mpiexec (OpenMPI, PMIx or MPICH/Hydra set
/// these), so `crater sweep` run by hand never initialises MPI.
bool launchedByMpirun();

/// MPI_Init on construction, MPI_Finalize on destruction; one per process.
class MpiCommunicator final : public SweepCommunicator {
 public:
  MpiCommunicator();
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void barrier() override;
  std::vector<std::string> gatherToRoot(const std::vector<std::string>& mine) override;
  int maxOverRanks(int value) override;
  /// Ends every rank (after an error on one, so the others do not wait forever).
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace crater
