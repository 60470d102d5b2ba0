// Offsets table CSV (interfaces.md): header x_m,z_m,half_breadth_m; one row per point; rows of equal x form a
// station, listed keel to deck; stations in increasing x.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "floodline/engine/ship.hpp"
#include "floodline/hull/error.hpp"

namespace floodline::engine {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<hull::Station> read_offsets_csv(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path, "offsets file does not exist", "check the path (relative to the ship file)");
  std::ifstream in(path);
  if (!in.good()) throw InputError(path, "offsets file cannot be read", "check its permissions");
  std::string line;
  int line_no = 0;
  // Header (blank lines and # comments before it are skipped).
  while (std::getline(in, line)) {
    ++line_no;
    if (!trim(line).empty() && trim(line)[0] != '#') break;
  }
  const auto header = split(line);
  if (header != std::vector<std::string>{"x_m", "z_m", "half_breadth_m"})
    throw InputError(path + ":" + std::to_string(line_no), "the header is '" + trim(line) + "'",
                     "the first line must be x_m,z_m,half_breadth_m");
  std::vector<hull::Station> stations;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no);
    const auto cells = split(line);
    if (cells.size() != 3)
      throw InputError(where, "expected 3 values, found " + std::to_string(cells.size()),
                       "write x_m,z_m,half_breadth_m on each row");
    double v[3];
    static const char* names[3] = {"x_m", "z_m", "half_breadth_m"};
    for (int k = 0; k < 3; ++k) {
      try {
        std::size_t used = 0;
        v[k] = std::stod(cells[static_cast<std::size_t>(k)], &used);
        if (used != cells[static_cast<std::size_t>(k)].size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw InputError(where + " (column " + names[k] + ")",
                         "'" + cells[static_cast<std::size_t>(k)] + "' is not a number",
                         "write a number in metres");
      }
      if (!std::isfinite(v[k]))
        throw InputError(where + " (column " + names[k] + ")", "value is not finite", "replace NaN or inf");
    }
    if (v[2] < 0)
      throw InputError(where + " (column half_breadth_m)", "negative half-breadth",
                       "give the port half-breadth (>= 0); the hull is mirrored");
    if (stations.empty() || v[0] != stations.back().x_m) {
      if (!stations.empty() && v[0] < stations.back().x_m)
        throw InputError(where + " (column x_m)",
                         "station x = " + cells[0] + " m comes after a station at a larger x (" +
                             std::to_string(stations.back().x_m) + " m)",
                         "sort the stations by increasing x, from aft to forward");
      stations.push_back({v[0], {}, {}});
    }
    hull::Station& s = stations.back();
    if (!s.z_m.empty() && !(v[1] > s.z_m.back()))
      throw InputError(where + " (column z_m)",
                       "z does not increase within the station at x = " + cells[0] + " m",
                       "list each station's points from keel to deck with increasing z");
    s.z_m.push_back(v[1]);
    s.half_breadth_m.push_back(v[2]);
  }
  if (stations.size() < 2)
    throw InputError(path,
                     "found " + std::to_string(stations.size()) + " station(s); a hull needs at least two",
                     "give one station at each end");
  for (std::size_t i = 0; i < stations.size(); ++i)
    if (stations[i].z_m.size() < 2)
      throw InputError(path,
                       "the station at x = " + std::to_string(stations[i].x_m) + " m has a single point",
                       "give each station at least a keel and a deck point");
  return stations;
}

}  // namespace floodline::engine
