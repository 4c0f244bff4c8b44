// SPDX-License-Identifier: MIT
// The report's pictures that need a GL context: the contact sheets and one video per task.
// Internal to the reports module (report.cpp).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "reports/claims.h"
#include "reports/report.h"
#include "reports/report_plan.h"

namespace gs::reports::detail {

struct MediaOutputs {
  std::vector<std::string> files;  ///< paths written
  std::vector<std::string> notes;  ///< what was skipped and why
  std::string gl_renderer;         ///< GL_RENDERER; empty without a context
  std::set<std::string> sheets_made, videos_made;
};

/// Simulated seconds at the start of each run that its video shows.
double video_length_s(bool quick);

/// The first line of `ffmpeg -version`; empty when ffmpeg cannot be run.
std::string ffmpeg_version();

/// Renders DIR/figures/<sheet>.png for each sheet and DIR/videos/<run>.mp4 for each claim run
/// with `video` set, from the run folders under DIR/runs/. Without a GL context nothing is drawn,
/// without ffmpeg no video is made; a note says which and why.
MediaOutputs render_media(const ReportOptions& o, const std::vector<ClaimRun>& runs,
                          const std::vector<PageSheet>& sheets);

}  // namespace gs::reports::detail
