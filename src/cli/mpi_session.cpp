#include "mpi_session.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#ifdef FLOODLINE_HAVE_MPI
#include <mpi.h>
#endif

namespace floodline::cli {

namespace {
// Set by Open MPI's mpirun, by MPICH/Hydra and by Slurm's srun (PMI/PMIx) for each process they start.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

MpiSession::MpiSession() {
#ifdef FLOODLINE_HAVE_MPI
  if (!launched_by_mpi()) return;
  int already = 0;
  MPI_Initialized(&already);
  if (!already) {
    if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("MPI_Init failed");
    initialised_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef FLOODLINE_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

std::vector<std::string> MpiSession::gather(const std::string& text) const {
  if (size_ == 1) return {text};
  std::vector<std::string> out;
#ifdef FLOODLINE_HAVE_MPI
  const long long mine = static_cast<long long>(text.size());
  std::vector<long long> sizes(static_cast<std::size_t>(size_), 0);
  MPI_Gather(&mine, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (rank_ == 0) {
    out.resize(static_cast<std::size_t>(size_));
    out[0] = text;
    for (int r = 1; r < size_; ++r) {
      std::string& s = out[static_cast<std::size_t>(r)];
      s.resize(static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]));
      // Sent in pieces below 2^31 bytes (MPI counts are int).
      std::size_t at = 0;
      while (at < s.size()) {
        const int n = static_cast<int>(std::min<std::size_t>(s.size() - at, 1u << 30));
        MPI_Recv(s.data() + at, n, MPI_CHAR, r, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        at += static_cast<std::size_t>(n);
      }
    }
  } else {
    std::size_t at = 0;
    while (at < text.size()) {
      const int n = static_cast<int>(std::min<std::size_t>(text.size() - at, 1u << 30));
      MPI_Send(text.data() + at, n, MPI_CHAR, 0, 7, MPI_COMM_WORLD);
      at += static_cast<std::size_t>(n);
    }
  }
#endif
  return out;
}

std::string MpiSession::broadcast(const std::string& text) const {
  if (size_ == 1) return text;
  std::string out = rank_ == 0 ? text : std::string();
#ifdef FLOODLINE_HAVE_MPI
  long long size = static_cast<long long>(out.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  out.resize(static_cast<std::size_t>(size));
  std::size_t at = 0;  // in pieces below 2^31 bytes, as gather() sends
  while (at < out.size()) {
    const int n = static_cast<int>(std::min<std::size_t>(out.size() - at, 1u << 30));
    MPI_Bcast(out.data() + at, n, MPI_CHAR, 0, MPI_COMM_WORLD);
    at += static_cast<std::size_t>(n);
  }
#endif
  return out;
}

}  // namespace floodline::cli
