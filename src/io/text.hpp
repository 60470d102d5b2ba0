#pragma once
// Private: the small text parsing every reader of the engine needs (one place, one behaviour).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace floodline::engine::io {

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Comma-separated cells, trimmed; a trailing comma gives a trailing empty cell.
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The whole of `text` as a finite number; false for anything else (words, trailing characters, NaN, inf).
inline bool parse_finite(const std::string& text, double* value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) return false;
    *value = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace floodline::engine::io
