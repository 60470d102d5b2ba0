#pragma once
// Private: the small text parsing every reader of the engine needs (one place, one behaviour).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "floodline/base/error.hpp"

namespace floodline::io {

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

// The limits every text file is read within: a file of a few hundred megabytes or a line of more than a
// megabyte is not a ship's data (and /dev/zero, a FIFO or a folder is not a file). Checked before reading.
inline constexpr std::uintmax_t kMaxTextFileBytes = 256u << 20;
inline constexpr std::size_t kMaxLineBytes = 1u << 20;

// Opens a text file for reading, or throws InputError naming `path` and `what` ("offsets file", ...): the
// path must exist, be a regular file (not a folder or a device) and hold at most kMaxTextFileBytes.
inline std::ifstream open_text_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, what + " does not exist", "check the path");
  if (fs::is_directory(st)) throw InputError(path, what + " is a directory", "give the path of a file");
  if (!fs::is_regular_file(st))
    throw InputError(path, what + " is not a regular file (a device, FIFO or socket)",
                     "give the path of a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxTextFileBytes)
    throw InputError(path, what + " is larger than 256 MiB",
                     "give the file itself, not an archive or a device");
  std::ifstream in(path, std::ios::binary);
  if (!in.good()) throw InputError(path, what + " cannot be read", "check its permissions");
  return in;
}

// std::getline with a bound: a line longer than kMaxLineBytes is bad input (`where` names the file).
inline bool read_line(std::istream& in, std::string& line, const std::string& where) {
  if (!std::getline(in, line)) return false;
  if (line.size() > kMaxLineBytes)
    throw InputError(where, "a line is longer than 1 MiB", "this is not a text table: check the path");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

// Drops a UTF-8 byte-order mark (spreadsheets write one at the start of a CSV).
inline void strip_bom(std::string& line) {
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
}

}  // namespace floodline::io
