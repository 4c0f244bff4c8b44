// SPDX-License-Identifier: MIT
#include "reports/sheet_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/sheet.h"

namespace gs::reports {

namespace {

constexpr double kSwitchJump_rad = 5.0 * 3.14159265358979323846 / 180.0;

double rounded(double t_s, double step_s) { return step_s > 0 ? std::round(t_s / step_s) * step_s : t_s; }

/// Times at which the controller's target angle jumps (Alg. 2's phase switches).
std::vector<double> target_switch_times(const render::RunData& run) {
  std::vector<double> t;
  std::optional<double> prev;
  for (const render::FrameRecord& r : run.rows) {
    if (!r.target_theta_rad) continue;
    if (prev && std::abs(*r.target_theta_rad - *prev) > kSwitchJump_rad) t.push_back(r.t_s);
    prev = r.target_theta_rad;
  }
  return t;
}

/// The run's stages (frames = "mode-switches"): the first frame, the goal frame (the first row
/// in mode "done" within the length, else the length) and up to max_frames - 2 mode switches
/// between them, each at least switch_min_gap of the time to the goal from every frame chosen:
/// first the first switch into each mode (a new stage), in time order, then repeatedly the
/// switch farthest from those chosen. Each time is the saved frame's (snapshot_at_time), so that
/// the frames differ.
std::vector<double> mode_switch_times(const SheetSpec& sheet, const render::RunData& run, double length_s) {
  auto frame_s = [&](double t) { return run.snapshots[render::snapshot_at_time(run, t)].t_s; };
  double goal_s = length_s;
  std::vector<double> switches, first_entries;
  std::vector<std::string> seen = {run.rows.empty() ? std::string() : run.rows[0].mode};
  for (std::size_t i = 1; i < run.rows.size() && run.rows[i].t_s <= length_s; ++i) {
    const render::FrameRecord& r = run.rows[i];
    if (r.mode == run.rows[i - 1].mode) continue;
    if (r.mode == "done") {
      goal_s = r.t_s;
      break;
    }
    switches.push_back(r.t_s);
    if (std::find(seen.begin(), seen.end(), r.mode) == seen.end()) {
      seen.push_back(r.mode);
      first_entries.push_back(r.t_s);
    }
  }
  std::vector<double> chosen = {frame_s(0), frame_s(goal_s)};
  const double gap_s = sheet.switch_min_gap * goal_s;
  const auto slots = static_cast<std::size_t>(sheet.max_frames);
  auto distance = [&](double t) {
    double d = 1e300;
    for (double c : chosen) d = std::min(d, std::abs(t - c));
    return d;
  };
  for (double t : first_entries) {
    const double f = frame_s(t);
    if (chosen.size() < slots && distance(f) >= gap_s && distance(f) > 0) chosen.push_back(f);
  }
  while (chosen.size() < slots) {
    double best = -1, best_d = 0;
    for (double t : switches) {
      const double f = frame_s(t), d = distance(f);
      if (d > best_d) best = f, best_d = d;
    }
    if (best < 0 || best_d < gap_s) break;
    chosen.push_back(best);
  }
  return chosen;
}

}  // namespace

std::vector<double> sheet_times(const SheetSpec& sheet, const std::vector<const render::RunData*>& rows) {
  if (rows.empty() || rows.size() != sheet.rows.size())
    throw Error(fmt::format("sheet: {} runs for {} rows", rows.size(), sheet.rows.size()));
  double length_s = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i]->snapshots.empty())
      throw Error(fmt::format("{}: the run has no saved frame (robots.csv)", rows[i]->dir));
    const double end_s = rows[i]->snapshots.back().t_s;
    length_s = i == 0 ? end_s : std::min(length_s, end_s);
  }
  std::vector<double> t = sheet.times_s;
  if (sheet.mode_switches) t = mode_switch_times(sheet, *rows[0], length_s);
  for (double f : sheet.fractions) t.push_back(rounded(f * length_s, sheet.round_s));
  if (sheet.target_switches > 0) {
    const auto n = static_cast<std::size_t>(sheet.target_switches);
    std::vector<double> chosen;
    double last_s = 0;
    for (double s : target_switch_times(*rows[0]))
      if (chosen.size() < n && s > last_s + sheet.switch_min_gap * length_s) {
        chosen.push_back(s);
        last_s = s;
      }
    // Fewer switches than asked for (a short run): the k-th missing one is k/(N+1) of the way.
    for (std::size_t k = chosen.size() + 1; k <= n; ++k)
      chosen.push_back(rounded(length_s * static_cast<double>(k) / static_cast<double>(n + 1), sheet.round_s));
    t.insert(t.end(), chosen.begin(), chosen.end());
  }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

render::Image render_sheet(const FigureSpec& spec, const std::vector<const render::RunData*>& rows,
                           render::Renderer& renderer) {
  if (spec.kind != FigureKind::sheet)
    throw Error(fmt::format("{}: figure '{}' is not a contact sheet", spec.source, spec.name));
  const std::vector<double> times = sheet_times(spec.sheet, rows);
  render::ViewSettings view;
  view.width_px = spec.sheet.tile_width_px;
  view.height_px = spec.sheet.tile_height_px;
  view.draw_text = false;  // each tile carries its time instead
  std::vector<render::SheetTile> tiles;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const render::RunData& d = *rows[r];
    const std::string& label = spec.sheet.rows[r].label;
    render::ReplayCursor cursor(d);
    for (double t : times) {
      const std::size_t i = render::snapshot_at_time(d, t);
      tiles.push_back({renderer.render(cursor.scene(i), view),
                       fmt::format("{}{}t = {:.1f} s", label, label.empty() ? "" : ", ", d.snapshots[i].t_s)});
    }
  }
  render::SheetOptions so;
  so.columns = static_cast<int>(times.size());
  return render::compose_sheet(tiles, so);
}

std::string write_sheet_png(const render::Image& sheet, const std::string& out_dir, const std::string& name) {
  make_dirs(out_dir);
  const std::string path = out_dir + "/" + name + ".png";
  render::write_png(path, sheet, 6);
  return path;
}

std::vector<std::string> render_sheet_figure(const FigureSpec& spec, const std::string& out_dir,
                                             const FigureRunOptions& options) {
  if (spec.kind != FigureKind::sheet)
    throw Error(fmt::format("{}: figure '{}' is not a contact sheet", spec.source, spec.name));
  // The context first: without one, fail before minutes of simulation.
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>(render::RendererOptions{});
  } catch (const Error& e) {
    throw Error(fmt::format("figure '{}' is a contact sheet and needs an OpenGL context; none could be made ({})",
                            spec.name, e.what()));
  }
  std::vector<FigureJob> jobs = figure_jobs(spec, options.quick);
  make_dirs(out_dir);
  const std::string scratch = out_dir + "/." + spec.name + "-runs";
  std::filesystem::remove_all(scratch);
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{scratch};
  std::vector<std::string> dirs(spec.runs.size());
  for (FigureJob& j : jobs)
    for (std::size_t i = 0; i < spec.runs.size(); ++i)
      if (spec.runs[i].id == j.run_id) {
        dirs[i] = j.out_dir = fmt::format("{}/run{}", scratch, i + 1);
      }
  run_figure_jobs(jobs, options);
  std::vector<render::RunData> loaded;
  loaded.reserve(spec.runs.size());
  for (const std::string& d : dirs) loaded.push_back(render::load_run(d));
  std::vector<const render::RunData*> rows;
  for (const SheetRowSpec& row : spec.sheet.rows)
    for (std::size_t i = 0; i < spec.runs.size(); ++i)
      if (spec.runs[i].id == row.run) rows.push_back(&loaded[i]);
  return {write_sheet_png(render_sheet(spec, rows, *renderer), out_dir, spec.name)};
}

}  // namespace gs::reports
