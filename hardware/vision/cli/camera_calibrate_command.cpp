// SPDX-License-Identifier: MIT
// `globalswarm camera-calibrate --images 'calib/*.png' --board 9x6 --square-m 0.025 --out camera.toml`:
// the camera's intrinsics from chessboard pictures (hardware/vision/camera_calibration.h), written
// as a [camera] table to merge into rig.toml; prints the reprojection error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/cli/registry.h"
#include "core/error.h"
#include "hardware/vision/camera_calibration.h"

namespace gs::hardware::vision {
namespace {

struct Args {
  std::string images, board = "9x6", out;
  double square_m = 0.025;
  int min_views = 5;
  bool quiet = false;
};

void run(const Args& a) {
  CalibrationOptions o;
  parse_board(a.board, o.board_cols, o.board_rows);
  o.square_m = a.square_m;
  o.min_views = a.min_views;
  const auto images = expand_images(a.images);
  const CalibrationResult r = calibrate_camera(images, o);
  write_file_atomic(a.out, calibration_toml(r, o));
  if (a.quiet) return;
  for (std::size_t i = 0; i < r.used.size(); ++i)
    fmt::print("  {}: board found, reprojection RMS {:.3f} px\n", r.used[i], r.per_view_rms_px[i]);
  for (const auto& p : r.rejected) fmt::print("  {}: board not found (not used)\n", p);
  const auto& c = r.camera;
  fmt::print(
      "{}x{}: fx = {:.2f} fy = {:.2f} cx = {:.2f} cy = {:.2f} px, dist = [{:.5f}, {:.5f}, {:.5f}, {:.5f}, "
      "{:.5f}]\n",
      c.image_width_px, c.image_height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px, c.dist[0], c.dist[1], c.dist[2],
      c.dist[3], c.dist[4]);
  fmt::print("reprojection error: {:.4f} px RMS over {} views -> {}\n", r.rms_px, r.used.size(), a.out);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("camera-calibrate", "The overhead camera's intrinsics from chessboard images");
  cmd->add_option("--images", a->images, "Glob of the chessboard images (quote it), e.g. 'calib/*.png'")->required();
  cmd->add_option("--board", a->board, "Inner corners COLSxROWS (default 9x6: a board of 10 x 7 squares)");
  cmd->add_option("--square-m", a->square_m, "Side of one square, m (default 0.025)");
  cmd->add_option("--min-views", a->min_views, "Images the board must be found in (default 5)");
  cmd->add_option("--out", a->out, "camera.toml to write ([camera] intrinsics)")->required();
  cmd->add_flag("--quiet", a->quiet, "Print nothing");
  cmd->callback([a] { run(*a); });
}

}  // namespace
}  // namespace gs::hardware::vision

GS_REGISTER_COMMAND(camera_calibrate, 64, gs::hardware::vision::setup);
