// SPDX-License-Identifier: MIT
#include "reports/report_media.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "reports/sheet_figure.h"
#include "render/live_frames.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "render/run_reader.h"
#include "render/video.h"

namespace gs::reports::detail {

namespace fs = std::filesystem;

namespace {

/// Runs a fixed command and returns its first output line ("" when it fails).
std::string first_line_of(const char* command) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command, "r"), pclose);
  if (!p) return "";
  char buf[512];
  if (!fgets(buf, sizeof buf, p.get())) return "";
  std::string s(buf);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

/// Run folders loaded once, by path.
class RunCache {
 public:
  const render::RunData& get(const std::string& dir) {
    auto it = loaded_.find(dir);
    if (it == loaded_.end()) it = loaded_.emplace(dir, render::load_run(dir)).first;
    return it->second;
  }

 private:
  std::map<std::string, render::RunData> loaded_;
};

/// The kind = "sheet" definitions, each as DIR/figures/NAME.png.
void render_sheets(const std::vector<PageSheet>& sheets, const std::string& fig_dir, render::Renderer& renderer,
                   RunCache& cache, MediaOutputs& out) {
  for (const PageSheet& s : sheets) {
    std::vector<const render::RunData*> rows;
    for (const SheetRowSpec& row : s.spec->sheet.rows)
      for (std::size_t i = 0; i < s.spec->runs.size(); ++i)
        if (s.spec->runs[i].id == row.run) rows.push_back(&cache.get(s.run_dirs[i]));
    out.files.push_back(write_sheet_png(render_sheet(*s.spec, rows, renderer), fig_dir, s.spec->name));
    out.sheets_made.insert(s.spec->name);
  }
}

/// One video per claim run with `video` set: its first video_length_s() simulated seconds at
/// twice real time, 640 x 360.
void render_videos(const ReportOptions& o, const std::vector<ClaimRun>& runs, render::Renderer& renderer,
                   RunCache& cache, MediaOutputs& out) {
  const std::string runs_dir = o.out_dir + "/runs", vid_dir = o.out_dir + "/videos";
  const double video_s = video_length_s(o.quick);
  std::vector<std::pair<std::string, std::vector<std::size_t>>> plan;  // run, snapshots
  long total = 0;
  for (const ClaimRun& c : runs) {
    if (!c.video) continue;
    const render::RunData& d = cache.get(runs_dir + "/" + c.name);
    std::vector<std::size_t> picks;
    for (std::size_t i = 0; i < d.snapshots.size(); ++i)
      if (d.snapshots[i].t_s <= video_s + 1e-9) picks.push_back(i);
    total += static_cast<long>(picks.size());
    plan.emplace_back(c.name, std::move(picks));
  }
  if (ffmpeg_version().empty()) {
    out.notes.push_back("Videos were skipped: the ffmpeg command is not available.");
    return;
  }
  make_dirs(vid_dir);
  Progress progress("video frames", total, o.quiet);
  long done = 0;
  for (const auto& [name, picks] : plan) {
    const render::RunData& d = cache.get(runs_dir + "/" + name);
    const std::string frames = vid_dir + "/.frames-" + name;
    make_dirs(frames);
    render::ViewSettings view;
    view.width_px = 640;
    view.height_px = 360;
    {
      render::PngWriterPool pool(0, 1);
      render::ReplayCursor cursor(d);
      long n = 0;
      for (std::size_t i : picks) {
        pool.submit(frames + "/" + render::frame_file_name(n++), renderer.render(cursor.scene(i), view));
        progress.update(++done);
      }
      pool.finish();
    }
    render::VideoOptions vo;
    // Twice real time: the snapshots' simulated spacing, halved.
    const double dt = picks.size() >= 2 ? (d.snapshots[picks.back()].t_s - d.snapshots[picks.front()].t_s) /
                                              static_cast<double>(picks.size() - 1)
                                        : 0.1;
    vo.fps = std::clamp(2.0 / dt, 1.0, 60.0);
    vo.crf = 28;
    const std::string path = vid_dir + "/" + name + ".mp4";
    render::encode_video(frames, static_cast<long>(picks.size()), path, vo);
    fs::remove_all(frames);
    out.files.push_back(path);
    out.videos_made.insert(name);
  }
  progress.finish();
}

}  // namespace

double video_length_s(bool quick) { return quick ? 8.0 : 45.0; }

std::string ffmpeg_version() { return first_line_of("ffmpeg -hide_banner -version 2>/dev/null"); }

MediaOutputs render_media(const ReportOptions& o, const std::vector<ClaimRun>& runs,
                          const std::vector<PageSheet>& sheets) {
  MediaOutputs out;
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>(render::RendererOptions{});
    out.gl_renderer = renderer->description();
  } catch (const Error& e) {
    std::string names;
    for (const PageSheet& s : sheets) names += (names.empty() ? "" : ", ") + s.spec->name;
    out.notes.push_back(fmt::format(
        "Contact sheets ({}) and videos were skipped: no OpenGL context could be made ({}).", names, e.what()));
    return out;
  }
  RunCache cache;
  render_sheets(sheets, o.out_dir + "/figures", *renderer, cache, out);
  render_videos(o, runs, *renderer, cache, out);
  return out;
}

}  // namespace gs::reports::detail
