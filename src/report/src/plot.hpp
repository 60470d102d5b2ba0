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

// Text for a gnuplot single-quoted string or label: a quote becomes ’, enhanced-text specials are literal,
// control characters (a newline would end the command and start another) replaced by a space.
std::string gp_text(const std::string& s);
// Throws std::runtime_error unless the script can run no program: outside quoted strings no backquote, no
// `system`, no line starting with `!` (a shell escape), no `@` (macros); inside double quotes no backquote
// (gnuplot substitutes there); no filename starting with `<` (a pipe). Every script passes this before
// gnuplot sees it.
void check_script_is_inert(const std::string& script);
std::string html_escape(const std::string& s);
// The report body as it reaches the page: every '<' that does not open a tag the report writes (a known
// element with known attributes; links only to data/, figures/ or #anchors; images only as embedded SVG) is
// escaped, and so is every '&' that does not start an entity. Markup in a ship's names, in a verdict or in
// a message therefore shows as text whichever caller forgot to escape it.
std::string sanitize_html(const std::string& html);
std::string base64(const std::string& bytes);

}  // namespace floodline::report::detail
