#pragma once
// MPI for the design sweeps, at the command line's boundary (architecture.md: never inside the numeric
// layers). Initialised only when the program was started by an MPI launcher (mpirun, mpiexec, srun), so a
// plain `floodline study` never touches MPI; without MPI at build time every session is one rank.
#include <string>
#include <vector>

namespace floodline::cli {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's text, in rank order, on rank 0 (empty on the others).
  std::vector<std::string> gather(const std::string& text) const;
  // Rank 0's text, on every rank (what the others pass is ignored).
  std::string broadcast(const std::string& text) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace floodline::cli
