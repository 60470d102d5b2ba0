#pragma once
// Report plumbing: CSV data files, gnuplot runs (svg terminal), base64 for data URIs. Internal to the engine.
#include <filesystem>
#include <string>
#include <vector>

namespace floodline::report::detail {

// Writes `dir/data/<name>.csv` (header, then rows of numbers printed to 10 significant digits; NaN as empty).
// Returns the path relative to `dir`.
std::string write_csv(const std::filesystem::path& dir, const std::string& name, const std::string& header,
                      const std::vector<std::vector<double>>& rows);

// Runs gnuplot on `body` (commands after the terminal and output are set; the working folder is `dir`, so
// data files are `data/<name>.csv`). Writes `dir/figures/<name>.gp`, `.svg` and on failure `.log`; returns
// the SVG text. Throws std::runtime_error naming the script when gnuplot is missing or fails.
std::string render_svg(const std::filesystem::path& dir, const std::string& gnuplot, const std::string& name,
                       int width, int height, const std::string& body);

// A figure with no data: the axes and a centred message (the ship sinks, capsizes, ...).
std::string message_plot(const std::string& title, const std::string& message);

// Quoted for gnuplot's single-quoted strings and labels.
std::string gp_text(const std::string& s);
std::string html_escape(const std::string& s);
std::string base64(const std::string& bytes);

}  // namespace floodline::report::detail
