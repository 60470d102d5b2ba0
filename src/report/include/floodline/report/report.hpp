#pragma once
// The report a stability engineer reads: one self-contained HTML file (works offline; the figures are SVG
// embedded as data URIs) plus every figure as SVG and its data as CSV, and report.json with the numbers.
// Figures are drawn by gnuplot (Debian's gnuplot-nox, svg terminal) from the same results the JSON carries.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "floodline/base/error.hpp"
#include "floodline/base/progress.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/ship.hpp"

namespace floodline::report {

// The file that marks a folder as a floodline report: a report is written only into a folder that is new,
// empty, or holds this file (a previous report), unless `overwrite` is set.
inline constexpr const char* kReportMarker = ".floodline-report";

// The report folder holds other files and no previous report (and ReportOptions::overwrite is not set).
class ReportFolderInUse : public InputError {
 public:
  using InputError::InputError;
};

struct ReportOptions {
  std::string output_dir;
  bool overwrite = false;  // write into a non-empty folder that holds no previous report
  std::string
      damage_loadcase;  // load case of the damage GZ curves; empty: the subdivision's ds, else the first
  bool index = true;    // the SOLAS index (when the ship file has `subdivision:`)
  // Its GZ curves in full, for the per-case GZmax and range (regulations::IndexOptions::
  // stop_gz_curves_at_targets false); by default they stop once s is capped and show as lower bounds.
  bool full_gz_curves = false;
  // Encounter frequency (rad/s) for γ, the Mathieu operating points and the roll simulations; empty: twice
  // the intact natural roll frequency of the damage load case (principal parametric resonance).
  std::optional<double> omega_rad_s;
  std::optional<double> alpha;  // α for the γ radial plot (the study's 3.783); empty: (ω_m/ω)² per load case
  engine::DamagedGm damaged_gm = engine::DamagedGm::lost_buoyancy;  // which damaged GM γ is computed from
  std::string gnuplot = "gnuplot";
  ProgressCallback progress;  // told after each step (task: the step just finished)
  void validate() const;  // throws InputError: no folder, gnuplot not named, ω or α not positive and finite
};

struct ReportFigure {
  std::string id, title, svg_file, data_file;  // files relative to the output folder
};

struct ReportResult {
  std::string html_path, json_path;
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;  // what the report says instead of a result (the ship sinks, capsizes, ...)
};

// Writes DIR/report.html, DIR/report.json, DIR/figures/*.svg (+ the gnuplot scripts), DIR/data/*.csv.
// Throws InputError for an unusable folder or load case, std::runtime_error when gnuplot is missing or fails
// (the message says what to install). Physical outcomes (sinking, capsizing, no positive range) are shown in
// the report, never thrown.
ReportResult write_report(const engine::Ship& ship, const ReportOptions& options);

}  // namespace floodline::report
