// SPDX-License-Identifier: MIT
#include "render/run_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/csv.h"
#include "core/error.h"
#include "core/scenario.h"
#include "render/run_source.h"

namespace gs::render {
namespace {

void require_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": missing (not a file in the run folder)");
}

std::vector<FrameRecord> read_trajectory(const std::string& path) {
  CsvReader csv(path);
  const int c_step = csv.require("step"), c_t = csv.require("t_s"), c_mode = csv.require("mode"),
            c_ox = csv.require("object_x_m"), c_oy = csv.require("object_y_m"), c_oth = csv.require("object_theta_rad"),
            c_mx = csv.require("mean_x_m"), c_my = csv.require("mean_y_m"), c_vx = csv.require("var_x_m2"),
            c_vy = csv.require("var_y_m2"), c_cov = csv.require("cov_xy_m2"), c_gx = csv.require("goal_x_m"),
            c_gy = csv.require("goal_y_m"), c_ux = csv.require("u_x_N"), c_uy = csv.require("u_y_N"),
            c_nc = csv.require("n_contact"), c_ti = csv.require("torque_input_Nm"),
            c_tc = csv.require("torque_contact_Nm");
  const int c_tt = csv.find("target_theta_rad"), c_la = csv.find("line_a"), c_lb = csv.find("line_b"),
            c_lc = csv.find("line_c"), c_lm = csv.find("light_mask");
  std::vector<FrameRecord> rows;
  while (csv.next()) {
    FrameRecord f;
    f.step = static_cast<long>(csv.integer(c_step));
    if (!rows.empty() && f.step <= rows.back().step) {
      input_error(
          path, csv.line(), "step",
          "steps must increase (" + std::to_string(f.step) + " after " + std::to_string(rows.back().step) + ")");
    }
    f.t_s = csv.number(c_t);
    f.mode = std::string(csv.cell(c_mode));
    if (f.mode.empty()) input_error(path, csv.line(), "mode", "empty cell");
    f.object_x_m = csv.number(c_ox);
    f.object_y_m = csv.number(c_oy);
    f.object_theta_rad = csv.number(c_oth);
    f.mean_x_m = csv.number(c_mx);
    f.mean_y_m = csv.number(c_my);
    f.var_x_m2 = csv.number(c_vx);
    f.var_y_m2 = csv.number(c_vy);
    f.cov_xy_m2 = csv.number(c_cov);
    f.goal_x_m = csv.number(c_gx);
    f.goal_y_m = csv.number(c_gy);
    f.u_x_N = csv.number(c_ux);
    f.u_y_N = csv.number(c_uy);
    f.n_contact = static_cast<long>(csv.integer(c_nc));
    f.torque_input_Nm = csv.number(c_ti);
    f.torque_contact_Nm = csv.number(c_tc);
    if (c_tt >= 0) f.target_theta_rad = csv.optional_number(c_tt);
    if (c_la >= 0 && c_lb >= 0 && c_lc >= 0) {
      const auto a = csv.optional_number(c_la), b = csv.optional_number(c_lb), c = csv.optional_number(c_lc);
      if (a && b && c) {
        f.line = TargetLine{*a, *b, *c};
      } else if (a || b || c) {
        input_error(path, csv.line(), "line_a", "line_a, line_b and line_c must all be given or all be empty");
      }
    }
    if (c_lm >= 0 && !csv.cell(c_lm).empty()) {
      const std::int64_t m = csv.integer(c_lm);
      if (m < 0 || m > 255) input_error(path, csv.line(), "light_mask", "must be 0..255");
      f.light_mask = int(m);
    }
    rows.push_back(std::move(f));
  }
  if (rows.empty()) throw Error(path + ": no data rows");
  return rows;
}

std::vector<RobotSnapshot> read_robots(const std::string& path, int robot_count, const std::vector<FrameRecord>& rows,
                                       const std::string& traj_path) {
  CsvReader csv(path);
  const int c_step = csv.require("step"), c_t = csv.require("t_s"), c_id = csv.require("id"), c_x = csv.require("x_m"),
            c_y = csv.require("y_m");
  const int c_rho = csv.find("rho");
  std::vector<RobotSnapshot> snaps;
  std::size_t row = 0;
  long first_line = 0;
  auto close_snapshot = [&](long line) {
    if (snaps.empty()) return;
    const RobotSnapshot& s = snaps.back();
    if (static_cast<int>(s.robots.size()) != robot_count) {
      input_error(path, line, "id",
                  "step " + std::to_string(s.step) + " has " + std::to_string(s.robots.size()) +
                      " robots; the scenario has " + std::to_string(robot_count));
    }
  };
  while (csv.next()) {
    const long step = static_cast<long>(csv.integer(c_step));
    if (snaps.empty() || step != snaps.back().step) {
      if (!snaps.empty() && step < snaps.back().step) {
        input_error(path, csv.line(), "step", "steps must not decrease");
      }
      close_snapshot(csv.line());
      RobotSnapshot s;
      s.step = step;
      s.t_s = csv.number(c_t);
      while (row < rows.size() && rows[row].step < step) ++row;
      if (row == rows.size() || rows[row].step != step) {
        input_error(path, csv.line(), "step",
                    "step " + std::to_string(step) + " has no row in " + traj_path +
                        " (trajectory stride must divide the robots stride)");
      }
      s.row = row;
      s.robots.reserve(static_cast<std::size_t>(std::max(0, robot_count)));
      snaps.push_back(std::move(s));
      first_line = csv.line();
    }
    RobotSnapshot& s = snaps.back();
    const std::int64_t id = csv.integer(c_id);
    if (id != static_cast<std::int64_t>(s.robots.size())) {
      input_error(path, csv.line(), "id",
                  "expected robot id " + std::to_string(s.robots.size()) + ", got " + std::to_string(id));
    }
    RobotSample r;
    r.x_m = csv.number(c_x);
    r.y_m = csv.number(c_y);
    if (c_rho >= 0) {
      const std::int64_t rho = csv.integer(c_rho);
      if (rho != 0 && rho != 1) input_error(path, csv.line(), "rho", "must be 0 or 1");
      r.contact = rho == 1;
    }
    s.robots.push_back(r);
  }
  (void)first_line;
  close_snapshot(csv.line());
  if (snaps.empty()) throw Error(path + ": no data rows (no robot snapshots to render)");
  return snaps;
}

}  // namespace

RunData load_run(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(dir + ": run folder not found");
  RunData run;
  run.dir = dir;
  const std::string scen = dir + "/scenario.toml", traj = dir + "/trajectory.csv", robots = dir + "/robots.csv";
  require_file(scen);
  require_file(traj);
  require_file(robots);
  run.geometry = scene_geometry(load_scenario_file(scen));
  run.rows = read_trajectory(traj);
  run.snapshots = read_robots(robots, run.geometry.robot_count, run.rows, traj);
  return run;
}

Scene ReplayCursor::scene(std::size_t i) {
  const RobotSnapshot& snap = run_.snapshots.at(i);
  if (next_row_ > snap.row + 1) {  // going backwards: rebuild the trails
    trails_.clear();
    next_row_ = 0;
  }
  for (; next_row_ <= snap.row; ++next_row_) trails_.add(run_.rows[next_row_], run_.geometry.trail_every_steps);
  return build_scene(run_.geometry, run_.rows[snap.row], snap.robots, trails_);
}

std::size_t snapshot_at_time(const RunData& run, double t_s) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < run.snapshots.size(); ++i) {
    if (std::abs(run.snapshots[i].t_s - t_s) < std::abs(run.snapshots[best].t_s - t_s)) best = i;
  }
  return best;
}

}  // namespace gs::render
