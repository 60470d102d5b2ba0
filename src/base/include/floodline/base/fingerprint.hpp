#pragma once
// A 128-bit fingerprint of a computation's inputs, for caches whose entries must be exactly what computing
// again would give (regulations::FloodingCache, engine::CarvingCache): two independent 64-bit streams over
// the raw bits of every number and string fed in, so a different input changes both with probability
// 1 - 2^-128. Numbers are taken by their bits: -0.0 and 0.0 differ, as they may in what reads them.
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

namespace floodline {

class Fingerprint {
 public:
  void word(std::uint64_t w) {
    a_ = mix(a_ ^ w) * 0x9E3779B97F4A7C15ull;
    b_ = mix(b_ + w * 0xC2B2AE3D27D4EB4Full + 0x165667B19E3779F9ull);
  }
  void number(double v) {
    std::uint64_t w;
    std::memcpy(&w, &v, sizeof w);
    word(w);
  }
  void text(const std::string& t) {
    word(t.size());
    for (unsigned char c : t) word(c);
  }
  void combine(const Fingerprint& f) {
    word(f.a_);
    word(f.b_);
  }
  using Value = std::pair<std::uint64_t, std::uint64_t>;
  Value value() const { return {a_, b_}; }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t a_ = 0x243F6A8885A308D3ull, b_ = 0x13198A2E03707344ull;
};

// For unordered containers keyed by a fingerprint's value (its bits are already mixed).
struct FingerprintHash {
  std::size_t operator()(const Fingerprint::Value& k) const {
    return static_cast<std::size_t>(k.first ^ (k.second << 1));
  }
};

}  // namespace floodline
