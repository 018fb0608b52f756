#include "mpi/mpi_communicator.hpp"

#include <mpi.h>

#include <cstdlib>
#include <numeric>

namespace crater {

bool launchedByMpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (const char* value = std::getenv(name); value && *value) return true;
  }
  return false;
}

MpiCommunicator::MpiCommunicator() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::barrier() { MPI_Barrier(MPI_COMM_WORLD); }

std::vector<std::string> MpiCommunicator::gatherToRoot(const std::vector<std::string>& mine) {
  // The strings travel as one buffer per rank, each string ended by '\0'.
  std::string packed;
  for (const std::string& s : mine) packed += s + '\0';
  int length = static_cast<int>(packed.size());
  std::vector<int> lengths(static_cast<std::size_t>(size_), 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
  std::string all;
  if (rank_ == 0) {
    std::exclusive_scan(lengths.begin(), lengths.end(), offsets.begin(), 0);
    all.resize(static_cast<std::size_t>(offsets.back() + lengths.back()));
  }
  MPI_Gatherv(packed.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
              0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (std::size_t start = 0; start < all.size();) {
    const std::size_t end = all.find('\0', start);
    out.push_back(all.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

int MpiCommunicator::maxOverRanks(int value) {
  int result = value;
  MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return result;
}

void MpiCommunicator::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace crater
