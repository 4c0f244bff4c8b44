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
