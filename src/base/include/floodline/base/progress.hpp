#pragma once
// Progress of a long calculation, as the library reports it: the library calls the callback, only the
// command line draws (a bar on a terminal, to stderr). The callback may be called from worker threads, one
// call at a time (parallel_for serialises them); it must be cheap and must not throw.
#include <cstddef>
#include <functional>
#include <string_view>

namespace floodline {

struct Progress {
  std::string_view task;  // what is being counted: "flooding calculations", "chart rows", ...
  std::size_t done = 0;   // finished so far
  std::size_t total = 0;  // to do in all (0 when unknown)
};
using ProgressCallback = std::function<void(const Progress&)>;

}  // namespace floodline
