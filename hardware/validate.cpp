// SPDX-License-Identifier: MIT
#include "hardware/validate.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>

#include "core/atomic_file.h"
#include "core/controllers/task.h"
#include "core/error.h"
#include "core/kilobot.h"
#include "core/recording.h"
#include "core/stats.h"
#include "hardware/light_program.h"
#include "hardware/light_rig.h"
#include "hardware/signal_guard.h"
#include "hardware/tracker.h"
#include "hardware/tracker_input.h"

namespace gs::hardware {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kDuration:
      return "duration";
    case StopReason::kEndOfStream:
      return "end-of-stream";
    case StopReason::kSignal:
      return "signal";
    case StopReason::kTrackerSilent:
      return "tracker-silent";
    case StopReason::kRigError:
      return "rig-error";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

// CSV field with quotes when needed (rig lines are plain ASCII, but an ERR reason may hold commas).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

// The options checked before anything is opened; returns the run's duration in tracker seconds
// (--duration, or the scenario's run.duration_s).
double checked_duration_s(const Scenario& sc, const ValidateOptions& o) {
  if (o.port.empty()) throw Error("validate: --port is required");
  if (o.tracker.empty()) throw Error("validate: --tracker is required");
  if (o.out.empty()) throw Error("validate: --out is required");
  if (!(o.tracker_timeout_s > 0 && o.tracker_timeout_s <= 600))
    throw Error("validate: --tracker-timeout must be in (0, 600] s");
  if (!(o.frame_flush_s > 0 && o.frame_flush_s <= 1)) throw Error("validate: --frame-flush must be in (0, 1] s");
  const double duration_s = o.duration_s >= 0 ? o.duration_s : sc.run.duration_s;
  if (!std::isfinite(duration_s)) throw Error("validate: --duration must be finite");
  return duration_s;
}

// Every event of the light rig's driver, for rig_log.csv, and the count of acknowledged `L`
// commands. add() is called from the driver's threads (the caller's and the keep-alive's).
class RigLog {
 public:
  explicit RigLog(bool verbose) : verbose_(verbose) {}

  void add(const RigEvent& e) {
    std::lock_guard lk(mu_);
    events_.push_back(e);
    if (e.kind == RigEvent::Kind::kReceived && e.text.rfind("OK ", 0) == 0) ++acks_;
    if (verbose_) std::fprintf(stderr, "%10.4f %-12s %s\n", e.t_s, to_string(e.kind), e.text.c_str());
  }
  /// `L` commands acknowledged so far (the loop's and the final off).
  long acks() const {
    std::lock_guard lk(mu_);
    return acks_;
  }
  /// rig_log.csv: t_s,kind,text, one row per event.
  std::string csv() const {
    std::lock_guard lk(mu_);
    std::string rl = "t_s,kind,text\n";
    for (const auto& e : events_) rl += fmt::format("{:.6f},{},{}\n", e.t_s, to_string(e.kind), csv_field(e.text));
    return rl;
  }

 private:
  mutable std::mutex mu_;
  std::vector<RigEvent> events_;
  long acks_ = 0;
  bool verbose_;
};

// One row of loop.csv: a frame's tracker time, when it was complete, when its mask was sent and
// acknowledged (host clock, s), the mask, the controller's mode and the robots tracked.
struct LoopRow {
  double frame_t_s, received_s, sent_s, acked_s;
  unsigned mask;
  Mode mode;
  std::size_t n_robots;
};

// loop.csv: one row per frame.
std::string loop_csv(const std::vector<LoopRow>& rows) {
  std::string lp = "frame_t_s,received_s,sent_s,acked_s,mask,mode,n_robots\n";
  for (const auto& r : rows)
    lp += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{},{},{}\n", r.frame_t_s, r.received_s, r.sent_s, r.acked_s, r.mask,
                      gs::to_string(r.mode), r.n_robots);
  return lp;
}

// The closed loop from frame to frame: the previous frame's positions (for velocities), the
// controller's state, the mask in force, and what the run records.
class ClosedLoop {
 public:
  /// `camera`: the camera's rig when the frames come from camera:SOURCE (its [camera] table and
  /// rate go into the recording, and each row keeps its video frame index), else nullptr.
  /// `program`: an open-loop light program that drives the lights instead of the controller
  /// (empty: the controller); the run ends with it.
  ClosedLoop(const Scenario& sc, double camera_hz, double duration_s, const RecordingRig* camera, LightProgram program)
      : sc_(sc), duration_s_(std::min(duration_s, program.length_s())), program_(std::move(program)) {
    rec_.rig.rig = sc.rig;
    rec_.rig.robot_radius_m = sc.robots.radius_m;
    rec_.rig.camera_hz = camera_hz;
    if (camera) {
      rec_.rig.camera = camera->camera;
      rec_.rig.camera_hz = camera->camera_hz;
      rec_.has_frame = true;
    }
  }

  /// One complete tracker frame: recorded, turned into a measurement and, through the
  /// scenario's controller, into a light mask that is sent and acknowledged. Returns true when
  /// the frame reaches the run's duration.
  bool on_frame(const TrackerFrame& f, LightRig& rig, const std::function<double()>& clock_s, ValidateResult& res) {
    if (first_) {
      t_first_ = f.t_s;
      first_ = false;
    }
    t_last_ = f.t_s;
    ++res.frames;
    record(f, res);
    const Measurement m = measure(f, res.frames - 1);
    Mode mode = state_.mode;
    const unsigned mask = control_mask(m, mode);
    if (int(mask) != current_mask_) {
      rec_.lights.push_back({f.t_s, mask});
      current_mask_ = int(mask);
      ++res.light_changes;
    }
    const double sent = clock_s();
    rig.set_mask(std::uint8_t(mask));
    const double acked = clock_s();
    rows_.push_back({f.t_s, f.received_s, sent, acked, mask, mode, f.robots.size()});
    lat_sum_ += acked - f.received_s;
    ++lat_n_;
    res.latency_max_s = std::max(res.latency_max_s, acked - f.received_s);
    return f.t_s - t_first_ >= duration_s_;
  }

  /// After the lights went off: the final off in the recorded lights (none recorded: all off at
  /// the last frame) and the mean latency.
  void finish(ValidateResult& res) {
    if (current_mask_ > 0)
      rec_.lights.push_back({std::max(t_last_, rec_.lights.empty() ? 0.0 : rec_.lights.back().t_s), 0u});
    if (rec_.lights.empty()) rec_.lights.push_back({t_last_, 0u});
    res.latency_mean_s = lat_n_ ? lat_sum_ / double(lat_n_) : 0;
  }

  const Recording& recording() const { return rec_; }
  const std::vector<LoopRow>& rows() const { return rows_; }
  double span_s() const { return first_ ? 0.0 : t_last_ - t_first_; }

 private:
  // The frame's robots and object into the recording, the object's first and last angle into res.
  void record(const TrackerFrame& f, ValidateResult& res) {
    for (const auto& r : f.robots) {
      Detection d{f.t_s, int(r.id), r.x_m, r.y_m};
      d.frame = f.frame_index;
      rec_.robots.push_back(d);
    }
    if (f.objects.empty()) return;
    const auto& ob = f.objects.front();
    rec_.object.push_back({f.t_s, ob.x_m, ob.y_m, ob.theta_rad, f.frame_index});
    if (!res.has_object) res.first_theta_rad = ob.theta_rad;
    res.has_object = true;
    res.last_theta_rad = ob.theta_rad;
  }

  // The controller's input: the statistics of the tracked robots (velocities from the same ids
  // in the previous frame) and the object's pose from its object line.
  Measurement measure(const TrackerFrame& f, long step) {
    pos_.clear();
    vel_.clear();
    std::map<std::int64_t, Vec2> now;
    for (const auto& r : f.robots) {
      const Vec2 p{r.x_m, r.y_m};
      pos_.push_back(p);
      Vec2 v{0, 0};
      if (have_prev_ && f.t_s > prev_t_) {
        auto it = prev_.find(r.id);
        if (it != prev_.end()) v = (1.0 / (f.t_s - prev_t_)) * (p - it->second);
      }
      vel_.push_back(v);
      now[r.id] = p;
    }
    prev_ = std::move(now);
    prev_t_ = f.t_s;
    have_prev_ = true;
    Measurement m;
    m.step = step;
    m.t_s = f.t_s - t_first_;
    if (!pos_.empty()) m.swarm = swarm_stats(pos_, vel_);
    if (!f.objects.empty()) {
      const auto& ob = f.objects.front();
      m.has_object = true;
      m.object = {ob.x_m, ob.y_m, ob.theta_rad};
      m.pivot_m = {sc_.object.pivot_x_m, sc_.object.pivot_y_m};
    }
    return m;
  }

  // gs::control() and kilobot::choose_lights(): the mask for this frame, and the controller's
  // mode in `mode`. All off without robots, or without the object when the scenario has one.
  unsigned control_mask(const Measurement& m, Mode& mode) {
    if (!program_.empty()) return program_.mask_at(m.t_s);
    if (pos_.empty() || !(m.has_object || sc_.object.kind == ObjectKind::none)) return 0u;
    const Command cmd = control(sc_, m, state_);
    mode = cmd.mode;
    return cmd.force_on ? kilobot::choose_lights(sc_.kilobot, cmd.u_N, m.t_s) : 0u;
  }

  const Scenario& sc_;
  const double duration_s_;
  const LightProgram program_;
  Recording rec_;
  std::vector<LoopRow> rows_;
  ControllerState state_;
  std::map<std::int64_t, Vec2> prev_;
  double prev_t_ = 0;
  bool have_prev_ = false, first_ = true;
  double t_first_ = 0, t_last_ = 0;
  int current_mask_ = -1;
  std::vector<Vec2> pos_, vel_;
  double lat_sum_ = 0;
  long lat_n_ = 0;
};

// Reads frames and runs the loop on each until a stop: a signal, the end of the tracker's
// stream, tracker_timeout_s without a frame (host clock), or the run's duration. The driver's
// errors (gs::Error) propagate.
void run_frames(TrackerInput& tracker, LightRig& rig, const SignalGuard& guard, ClosedLoop& loop,
                double tracker_timeout_s, const std::function<double()>& clock_s, ValidateResult& res) {
  auto last_frame_wall = clock_s();
  for (;;) {
    if (guard.stop_requested()) {
      res.reason = StopReason::kSignal;
      res.signal_number = guard.signal_number();
      return;
    }
    TrackerFrame f;
    const auto st = tracker.next(f, 0.05);
    if (st == TrackerSource::Status::kEnd) {
      res.reason = StopReason::kEndOfStream;
      return;
    }
    if (st == TrackerSource::Status::kTimeout) {
      if (clock_s() - last_frame_wall > tracker_timeout_s) {
        res.reason = StopReason::kTrackerSilent;
        return;
      }
      continue;
    }
    last_frame_wall = clock_s();
    if (loop.on_frame(f, rig, clock_s, res)) {
      res.reason = StopReason::kDuration;
      return;
    }
  }
}

}  // namespace

ValidateResult run_validate(const Scenario& sc, const ValidateOptions& o, const SignalGuard& guard) {
  const double duration_s = checked_duration_s(sc, o);
  LightProgram program =
      o.program.empty() ? scenario_light_program(sc.kilobot) : parse_light_program(o.program, o.program_repeat);
  if (o.program.empty() && o.program_repeat != 0) throw Error("validate: --repeat needs --program");
  const auto t0 = Clock::now();
  const std::function<double()> clock_s = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

  TrackerOptions topt;
  topt.frame_flush_s = o.frame_flush_s;
  topt.clock_s = clock_s;
  topt.expected_period_s = o.camera_hz > 0 ? 1.0 / o.camera_hz : 0;
  const auto tracker_input = open_tracker_input(o.tracker, topt, o.rig, sc);
  TrackerInput& tracker = *tracker_input;

  RigLog log(o.verbose);
  LightRigOptions ropt;
  ropt.ready_wait_s = o.ready_wait_s;
  ropt.reconnect_timeout_s = 2.0;
  ropt.clock_s = clock_s;
  ropt.on_event = [&log](const RigEvent& e) { log.add(e); };
  LightRig rig(o.port, ropt);
  make_dirs(o.out);

  ValidateResult res;
  res.open_loop = !program.empty();
  ClosedLoop loop(sc, o.camera_hz, duration_s, tracker.camera_rig(), std::move(program));
  try {
    run_frames(tracker, rig, guard, loop, o.tracker_timeout_s, clock_s, res);
  } catch (const Error& e) {
    res.reason = StopReason::kRigError;
    res.error = e.what();
  }
  rig.close();  // L 0, acknowledged (best effort when the rig is gone)
  loop.finish(res);
  res.wall_s = clock_s();
  const auto& ts = tracker.stats();
  res.malformed = ts.malformed;
  res.late = ts.late;
  res.input_summary = tracker.summary();
  res.gaps = ts.gaps;
  res.tracker_span_s = loop.span_s();
  add_summary_warnings(sc, res);

  write_recording(o.out, loop.recording());
  res.commands = log.acks();
  write_file_atomic(o.out + "/rig_log.csv", log.csv());
  write_file_atomic(o.out + "/loop.csv", loop_csv(loop.rows()));
  return res;
}

}  // namespace gs::hardware
