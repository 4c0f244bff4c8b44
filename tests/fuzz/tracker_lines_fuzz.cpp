// SPDX-License-Identifier: MIT
// The tracker's line stream (hardware/tracker.h): the input is a replay file read by
// TrackerSource, frame by frame, once with the default line limit and once with a tiny one (so
// that the too-long path is reached); every line also goes through parse_line() directly.
// Properties: frames come out with strictly increasing, finite t_s; robot ids and object names
// are unique within a frame; a regular file ends (kEnd) and never times out.
#include <cmath>
#include <set>
#include <string>

#include "core/error.h"
#include "hardware/tracker.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {
namespace {

void replay(const std::string& path, std::size_t max_line_bytes, std::size_t input_size) {
  hardware::TrackerOptions opt;
  opt.max_line_bytes = max_line_bytes;
  opt.frame_flush_s = 1e9;  // frames end on a later t_s or at the end: independent of timing
  opt.expected_period_s = 0.1;
  opt.clock_s = [] { return 0.0; };
  hardware::TrackerSource src(path, opt);
  hardware::TrackerFrame f;
  bool have_last = false;
  double last_t = 0;
  for (std::size_t frames = 0;; ++frames) {
    GS_FUZZ_CHECK(frames <= input_size, "more frames than input bytes");
    const auto st = src.next(f, 10.0);
    GS_FUZZ_CHECK(st != hardware::TrackerSource::Status::kTimeout, "a regular file timed out");
    if (st == hardware::TrackerSource::Status::kEnd) break;
    GS_FUZZ_CHECK(std::isfinite(f.t_s), "finite frame time");
    GS_FUZZ_CHECK(!have_last || f.t_s > last_t, "frame times increase");
    have_last = true;
    last_t = f.t_s;
    std::set<std::int64_t> ids;
    for (const auto& r : f.robots) {
      GS_FUZZ_CHECK(ids.insert(r.id).second, "unique robot ids in a frame");
      GS_FUZZ_CHECK(std::isfinite(r.x_m) && std::isfinite(r.y_m), "finite robot position");
    }
    std::set<std::string> names;
    for (const auto& o : f.objects) GS_FUZZ_CHECK(names.insert(o.name).second, "unique object names in a frame");
  }
  const auto& s = src.stats();
  GS_FUZZ_CHECK(s.malformed >= s.too_long && s.too_long >= 0 && s.late >= 0, "consistent counters");
}

}  // namespace

int tracker_lines(const std::uint8_t* data, std::size_t size) {
  const std::string_view in = as_text(data, size);
  for (std::size_t a = 0; a <= in.size();) {
    std::size_t b = in.find('\n', a);
    if (b == std::string_view::npos) b = in.size();
    hardware::TrackerSource::Parsed p;
    if (hardware::TrackerSource::parse_line(in.substr(a, b - a), p) && !p.is_header) {
      GS_FUZZ_CHECK(std::isfinite(p.t_s), "parse_line accepts only finite times");
      if (p.is_object) GS_FUZZ_CHECK(!p.object.name.empty(), "object names are not empty");
    }
    a = b + 1;
  }
  const std::string path = Scratch::get().write("tracker.csv", in);
  try {
    replay(path, 4096, size);
    replay(path, 24, size);
  } catch (const gs::Error&) {
    return 0;
  }
  return 0;
}

}  // namespace gs::fuzz
