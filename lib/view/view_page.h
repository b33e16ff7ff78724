#pragma once
/// @file view_page.h
/// The viewer page (docs/viewer.md): one self-contained HTML file with three.js (Debian's
/// libjs-three, read from its installed path and inlined), its OrbitControls, the page's
/// own script and style (lib/view/viewer.js, viewer.css, compiled in), and the data. It
/// loads nothing at viewing time. Two modes:
///  - recorded: the scene, the frames and the plotted columns are embedded; the page plays
///    them (play/pause, speed, time slider, orbit camera, linked plots with a cursor; the
///    URL hash #t=0.5 opens it paused at t = 0.5 s);
///  - live (myospace interactive): no data; the page opens a WebSocket to the server it
///    was loaded from and draws the frames streamed to it, and sends the user's commands.

#include <string>
#include <vector>

#include "io/table.h"
#include "model/scenario.h"
#include "view/view_scene.h"

namespace myospace {

/// Where Debian's libjs-three installs three.js (the minified build) and OrbitControls.
constexpr const char* kThreeJsPath = "/usr/share/javascript/three/three.min.js";
constexpr const char* kOrbitControlsPath = "/usr/share/javascript/three/examples/js/controls/OrbitControls.js";

/// three.js and OrbitControls, read from their installed paths (MYOSPACE_THREE_JS_DIR, the
/// directory holding three.min.js and examples/, overrides /usr/share/javascript/three).
/// @throws InputError naming the missing file and the package (libjs-three) that provides it.
std::string loadThreeJs();

/// A page's data columns to plot: the named ones (each must be a column of `table`:
/// InputError naming the column and listing close names), else the defaults: every
/// "<task>.error", then the three muscles of highest peak activation ("<m>.activation"),
/// else the first three "<coordinate>.q".
std::vector<std::string> choosePlotColumns(const Table& table, const std::vector<std::string>& requested);

struct RecordedViewOptions {
  std::string title;
  std::vector<std::string> plot_columns;  ///< empty: choosePlotColumns' defaults
  double max_rate = 60;                   ///< Hz: rows closer than 1/max_rate are skipped (0: all)
  const Scenario* scenario = nullptr;     ///< for the tasks' targets and the external forces
};

/// The frames of a trajectory table (a `myospace run` CSV: time, <coordinate>.q, ...):
/// q from the .q columns (a coordinate without one stays at its default), activations
/// from <m>.activation, task targets from <task>.target_x/_y/_z (an axis the task does
/// not control: its station's position), forces from the scenario's <force> windows.
/// @throws InputError naming the table's file for a missing time column or no rows.
std::string renderRecordedView(ViewScene& scene, const Table& table, const RecordedViewOptions& options);

/// The live page (no data; myospace interactive serves it and streams to it).
std::string renderLiveView(const std::string& title);

/// The page's own script and style (compiled in from lib/view/viewer.js and viewer.css).
const std::string& viewerScript();
const std::string& viewerStyle();

}  // namespace myospace
