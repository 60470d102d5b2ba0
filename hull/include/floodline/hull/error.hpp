#pragma once
// The one exception hierarchy for bad input (conventions.md §5). A physically bad outcome (the ship sinks,
// capsizes, has no positive range) is never an exception: it is a status in a result value.
#include <stdexcept>
#include <string>

namespace floodline {

// Bad input: a file, a key, a value or an argument that cannot be used. The message names where (file and
// line, or the key or argument), what is wrong and how to fix it, in the form
//   "<where>: <what>. Fix: <how>"
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& what, const std::string& fix)
      : std::runtime_error(where + ": " + what + (fix.empty() ? std::string() : ". Fix: " + fix)),
        where_(where),
        what_(what),
        fix_(fix) {}
  const std::string& where() const noexcept { return where_; }
  const std::string& problem() const noexcept { return what_; }
  const std::string& fix() const noexcept { return fix_; }

 private:
  std::string where_, what_, fix_;
};

// A mesh that is not a valid watertight hull (open, self-intersecting, degenerate, non-manifold).
class MeshError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace floodline
