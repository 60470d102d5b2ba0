#pragma once
// Running the floodline program from a test: exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "test_hulls.hpp"

namespace floodline::testing {

struct CliRun {
  int status;
  std::string out, err;
};

inline CliRun run(const std::string& args) {
  const auto dir = temp_dir("cli");
  // One stderr file per call and process: ctest runs tests in parallel processes.
  static int calls = 0;
  const std::string err_path =
      (dir / ("stderr-" + std::to_string(getpid()) + "-" + std::to_string(++calls) + ".txt")).string();
  const std::string cmd = std::string(FLOODLINE_EXE) + " " + args + " 2>" + err_path;
  CliRun r{};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WEXITSTATUS(st);
  std::ifstream e(err_path);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

}  // namespace floodline::testing
