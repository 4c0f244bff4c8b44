// SPDX-License-Identifier: MIT
// The pose benchmark's success map (pose_benchmark.h).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "reports/pose_benchmark.h"

namespace gs::reports {

namespace {

/// The four bins of the time to goal, as fractions of the runs' limit, and their colours (dark
/// to light: viridis at 0, 1/3, 2/3 and 0.9).
constexpr std::array<plot::Color, 4> kTimeColors = {plot::Color{0.267, 0.005, 0.329}, plot::Color{0.191, 0.407, 0.556},
                                                    plot::Color{0.208, 0.718, 0.473}, plot::Color{0.565, 0.843, 0.263}};

/// Half the length of the segment along a goal's angle, m.
constexpr double kSegmentHalf_m = 3.0;
/// Room to the right of the workspace for the legend, m.
constexpr double kLegendRoom_m = 34.0;

std::string deg_text(double rad) { return fmt::format("{:.0f}°", rad * 180.0 / std::numbers::pi); }

/// The object's outline at a pose, closed.
void add_outline(plot::Panel& p, const PoseBenchmarkSet& set, const Pose& at, std::string label) {
  const double a = set.object_length_m / 2, b = set.object_width_m / 2, c = std::cos(at.theta_rad),
               s = std::sin(at.theta_rad);
  std::vector<double> x, y;
  for (auto [i, j] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}}) {
    x.push_back(at.x_m + i * a * c - j * b * s);
    y.push_back(at.y_m + i * a * s + j * b * c);
  }
  p.add_line(std::move(label), x, y, {plot::colors::gray, 1.2, plot::Dash::dashed});
}

/// One panel: the runs of one set from one start at one noise level.
void add_panel(plot::Figure& fig, const PoseBenchmarkSet& set, const Pose& start, double noise_N) {
  std::vector<const PoseBenchmarkRun*> runs;
  for (const PoseBenchmarkRun& r : set.runs)
    if (same_pose(r.start, start) && r.noise_N == noise_N) runs.push_back(&r);
  if (runs.empty()) return;
  const auto held = std::count_if(runs.begin(), runs.end(), [](const PoseBenchmarkRun* r) { return r->held; });
  plot::Panel& p = fig.add_panel();
  p.title = fmt::format("{}, start ({:.1f}, {:.1f}, {}), noise {:g} N: {} of {} held", set.controller, start.x_m,
                        start.y_m, deg_text(start.theta_rad), noise_N, held, runs.size());
  p.x = {"x (m)", 0.0, set.width_m + kLegendRoom_m, "x_m"};
  p.y = {"y (m)", 0.0, set.height_m, "y_m"};
  p.legend = plot::LegendPosition::upper_right;
  // The walls, and the object where it starts.
  p.add_line("", {0, set.width_m, set.width_m, 0, 0}, {0, 0, set.height_m, set.height_m, 0},
             {plot::colors::black, 1.0, plot::Dash::solid});
  add_outline(p, set, start, "start");
  // Each goal's angle, a segment through it (under the markers).
  for (const PoseBenchmarkRun* r : runs) {
    const double c = std::cos(r->goal.theta_rad) * kSegmentHalf_m, s = std::sin(r->goal.theta_rad) * kSegmentHalf_m;
    p.add_line("", {r->goal.x_m - c, r->goal.x_m + c}, {r->goal.y_m - s, r->goal.y_m + s},
               {plot::Color{0.25, 0.25, 0.25}, 1.0, plot::Dash::solid});
  }
  // Held: coloured by the time to goal; failed: marked by the cause.
  const double bin_s = set.duration_s / 4;
  for (std::size_t b = 0; b < kTimeColors.size(); ++b) {
    std::vector<double> x, y;
    for (const PoseBenchmarkRun* r : runs) {
      if (!r->held) continue;
      const auto k = std::min<std::size_t>(3, static_cast<std::size_t>(std::max(0.0, r->time_to_goal_s / bin_s)));
      if (k != b) continue;
      x.push_back(r->goal.x_m);
      y.push_back(r->goal.y_m);
    }
    if (x.empty()) continue;
    p.add_scatter(fmt::format("held, goal at {:.0f}–{:.0f} s", b * bin_s, (b + 1) * bin_s), x, y, kTimeColors[b])
        .size_pt = 7;
  }
  struct Cause {
    const char *name, *label;
    plot::Marker marker;
    plot::Color color;
  };
  for (const Cause& c : {Cause{"wall", "failed: wall", plot::Marker::cross, plot::colors::red},
                         Cause{"split", "failed: split", plot::Marker::triangle, plot::colors::orange},
                         Cause{"timeout", "failed: timeout", plot::Marker::square, plot::colors::gray},
                         Cause{"", "run error", plot::Marker::plus, plot::colors::black}}) {
    std::vector<double> x, y;
    for (const PoseBenchmarkRun* r : runs)
      if (!r->held && (r->ok ? r->failure == c.name : *c.name == 0)) {
        x.push_back(r->goal.x_m);
        y.push_back(r->goal.y_m);
      }
    if (!x.empty()) p.add_scatter(c.label, x, y, c.color, c.marker).size_pt = 7;
  }
}

}  // namespace

plot::Figure pose_success_map(const std::vector<PoseBenchmarkSet>& sets) {
  plot::Figure fig;
  fig.title = "Pose benchmark: each goal held (colour: time to goal) or failed (marker: cause)";
  fig.share_x = true;
  for (const PoseBenchmarkSet& set : sets) {
    const PoseBenchmarkGroups g = pose_benchmark_groups(set);
    for (const Pose& s : g.starts)
      for (double n : g.noises_N) add_panel(fig, set, s, n);
  }
  if (fig.panels.empty()) throw Error("pose benchmark: no runs to draw");
  // The workspace keeps its aspect: about 4.4 pt per metre across the panel's width.
  fig.style.height_pt = 70 + 245.0 * static_cast<double>(fig.panels.size());
  return fig;
}

}  // namespace gs::reports
