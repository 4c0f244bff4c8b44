// SPDX-License-Identifier: MIT
// TrackerSource: the overhead vision system's output, read as a stream of frames.
//
// Why it exists: the closed loop needs the robots' and the object's positions at every camera
// frame, from whatever the vision program writes to: a file (replay), a FIFO, or a TCP socket
// on this machine. The stream is CSV-like lines, one per robot or object and frame:
//     t_s,id,x_m,y_m                      a robot (id: integer)
//     t_s,NAME,x_m,y_m,theta_rad          an object (NAME: not a number, e.g. "object", "door")
// with '#' comments, blank lines and header lines (first field "t_s") ignored. Lines with the
// same t_s form one frame; a frame ends when a line with a later t_s arrives, at end of input,
// or when no line came for frame_flush_s (so a live stream is not a frame behind).
// A live camera loses and delays frames, and a half-written line must not stop a run, so:
//  * a malformed line (wrong field count, not a finite number, over max_line_bytes) is skipped
//    and counted, never fatal;
//  * a late line (t_s not after the last frame handed out) is skipped and counted;
//  * a missing frame is only counted (gaps longer than 1.5 expected periods, when given).
// Units: seconds and metres, the table's frame (x east, y north), theta counter-clockwise from x.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gs::hardware {

struct TrackedRobot {
  std::int64_t id = 0;
  double x_m = 0, y_m = 0;
};

struct TrackedObject {
  std::string name;
  double x_m = 0, y_m = 0, theta_rad = 0;
};

struct TrackerFrame {
  double t_s = 0;         // the tracker's timestamp
  double received_s = 0;  // options.clock_s() when the frame was complete
  long frame_index = -1;  // the video's frame number (camera input), -1 for tracker lines
  std::vector<TrackedRobot> robots;
  std::vector<TrackedObject> objects;
};

struct TrackerStats {
  long lines = 0;           // lines read, all kinds
  long frames = 0;          // frames handed out
  long malformed = 0;       // skipped: bad field count or number, bad characters
  long too_long = 0;        // skipped: longer than max_line_bytes (also counted in malformed)
  long late = 0;            // skipped: t_s not after the last frame handed out
  long duplicates = 0;      // a robot id or object name repeated within a frame (the last one wins)
  long gaps = 0;            // frames missing, by expected_period_s
  long first_bad_line = 0;  // line number of the first malformed line (0 = none)
  /// Why the first malformed line was skipped: "SPEC:LINE: field 'F': reason" ("" = none).
  std::string first_bad_reason;
};

struct TrackerOptions {
  std::size_t max_line_bytes = 4096;
  double frame_flush_s = 0.1;       // silence that completes the current frame
  double expected_period_s = 0;     // camera period for gap counting; 0 = do not count gaps
  double connect_timeout_s = 2.0;   // tcp:// only
  std::function<double()> clock_s;  // for received_s; default steady clock since open
};

class TrackerSource {
 public:
  /// `spec`: "tcp://127.0.0.1:PORT" (or localhost; other hosts are refused), else a path to a
  /// file or FIFO. Throws gs::Error when it cannot be opened or connected.
  explicit TrackerSource(const std::string& spec, TrackerOptions options = {});
  ~TrackerSource();
  TrackerSource(const TrackerSource&) = delete;
  TrackerSource& operator=(const TrackerSource&) = delete;

  enum class Status { kFrame, kTimeout, kEnd };
  /// Waits at most `timeout_s` for the next complete frame.
  Status next(TrackerFrame& out, double timeout_s);
  const TrackerStats& stats() const { return stats_; }
  const std::string& spec() const { return spec_; }

  /// Parses one line into (t_s, robot or object). Returns false for a malformed line; true with
  /// is_header for a header. Exposed for tests and for the virtual rig's own checks.
  struct Parsed {
    bool is_header = false;
    bool is_object = false;
    double t_s = 0;
    TrackedRobot robot;
    TrackedObject object;
  };
  static bool parse_line(std::string_view line, Parsed& out);
  /// The same; on false, `why` says which field is wrong and how ("field 'x_m': ...").
  static bool parse_line(std::string_view line, Parsed& out, std::string* why);

 private:
  void handle_line(std::string_view line);
  void complete_current();
  bool read_some(int timeout_ms);  // false at end of input
  double now() const;

  std::string spec_;
  TrackerOptions opt_;
  int fd_ = -1;
  bool is_fifo_ = false, seen_data_ = false, eof_ = false;
  std::string buf_;
  bool skipping_long_ = false;
  long line_no_ = 0;
  double t0_wall_ = 0;
  bool have_current_ = false, have_emitted_ = false;
  double last_emitted_t_ = 0, last_line_wall_ = 0;
  TrackerFrame current_;
  std::vector<TrackerFrame> ready_;
  TrackerStats stats_;
};

}  // namespace gs::hardware
