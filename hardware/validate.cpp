// SPDX-License-Identifier: MIT
#include "hardware/validate.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "core/atomic_file.h"
#include "core/controllers/task.h"
#include "core/error.h"
#include "core/kilobot.h"
#include "core/recording.h"
#include "core/stats.h"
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

struct LoopRow {
  double frame_t_s, received_s, sent_s, acked_s;
  unsigned mask;
  Mode mode;
  std::size_t n_robots;
};

}  // namespace

ValidateResult run_validate(const Scenario& sc, const ValidateOptions& o, const SignalGuard& guard) {
  if (o.port.empty()) throw Error("validate: --port is required");
  if (o.tracker.empty()) throw Error("validate: --tracker is required");
  if (o.out.empty()) throw Error("validate: --out is required");
  if (!(o.tracker_timeout_s > 0 && o.tracker_timeout_s <= 600))
    throw Error("validate: --tracker-timeout must be in (0, 600] s");
  if (!(o.frame_flush_s > 0 && o.frame_flush_s <= 1)) throw Error("validate: --frame-flush must be in (0, 1] s");
  const double duration_s = o.duration_s >= 0 ? o.duration_s : sc.run.duration_s;
  if (!std::isfinite(duration_s)) throw Error("validate: --duration must be finite");

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto clock_s = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

  std::mutex log_mu;
  std::vector<RigEvent> log;
  long l_acks = 0;
  double last_ack_s = 0;

  TrackerOptions topt;
  topt.frame_flush_s = o.frame_flush_s;
  topt.clock_s = clock_s;
  topt.expected_period_s = o.camera_hz > 0 ? 1.0 / o.camera_hz : 0;
  const auto tracker_input = open_tracker_input(o.tracker, topt, o.rig, sc);
  TrackerInput& tracker = *tracker_input;

  LightRigOptions ropt;
  ropt.ready_wait_s = o.ready_wait_s;
  ropt.reconnect_timeout_s = 2.0;
  ropt.clock_s = clock_s;
  const bool verbose = o.verbose;
  ropt.on_event = [&](const RigEvent& e) {
    std::lock_guard lk(log_mu);
    log.push_back(e);
    if (e.kind == RigEvent::Kind::kReceived && e.text.rfind("OK ", 0) == 0) {
      ++l_acks;
      last_ack_s = e.t_s;
    }
    if (verbose) std::fprintf(stderr, "%10.4f %-12s %s\n", e.t_s, to_string(e.kind), e.text.c_str());
  };
  LightRig rig(o.port, ropt);
  make_dirs(o.out);

  Recording rec;
  rec.rig.rig = sc.rig;
  rec.rig.robot_radius_m = sc.robots.radius_m;
  rec.rig.camera_hz = o.camera_hz;
  if (const RecordingRig* cam = tracker.camera_rig()) {  // camera:SOURCE: its camera, frame indices
    rec.rig.camera = cam->camera;
    rec.rig.camera_hz = cam->camera_hz;
    rec.has_frame = true;
  }
  std::vector<LoopRow> rows;
  ValidateResult res;
  ControllerState state;
  std::map<std::int64_t, Vec2> prev;
  double prev_t = 0;
  bool have_prev = false, first = true;
  double t_first = 0, t_last = 0;
  int current_mask = -1;
  auto last_frame_wall = clock_s();
  std::vector<Vec2> pos, vel;
  double lat_sum = 0;
  long lat_n = 0;

  try {
    for (;;) {
      if (guard.stop_requested()) {
        res.reason = StopReason::kSignal;
        res.signal_number = guard.signal_number();
        break;
      }
      TrackerFrame f;
      const auto st = tracker.next(f, 0.05);
      if (st == TrackerSource::Status::kEnd) {
        res.reason = StopReason::kEndOfStream;
        break;
      }
      if (st == TrackerSource::Status::kTimeout) {
        if (clock_s() - last_frame_wall > o.tracker_timeout_s) {
          res.reason = StopReason::kTrackerSilent;
          break;
        }
        continue;
      }
      last_frame_wall = clock_s();
      if (first) {
        t_first = f.t_s;
        first = false;
      }
      t_last = f.t_s;
      ++res.frames;
      // Statistics of the tracked robots; velocities from the same ids in the previous frame.
      pos.clear();
      vel.clear();
      std::map<std::int64_t, Vec2> now;
      for (const auto& r : f.robots) {
        const Vec2 p{r.x_m, r.y_m};
        pos.push_back(p);
        Vec2 v{0, 0};
        if (have_prev && f.t_s > prev_t) {
          auto it = prev.find(r.id);
          if (it != prev.end()) v = (1.0 / (f.t_s - prev_t)) * (p - it->second);
        }
        vel.push_back(v);
        now[r.id] = p;
        Detection d{f.t_s, int(r.id), r.x_m, r.y_m};
        d.frame = f.frame_index;
        rec.robots.push_back(d);
      }
      prev = std::move(now);
      prev_t = f.t_s;
      have_prev = true;
      Measurement m;
      m.step = res.frames - 1;
      m.t_s = f.t_s - t_first;
      if (!pos.empty()) m.swarm = swarm_stats(pos, vel);
      if (!f.objects.empty()) {
        const auto& ob = f.objects.front();
        m.has_object = true;
        m.object = {ob.x_m, ob.y_m, ob.theta_rad};
        m.pivot_m = {sc.object.pivot_x_m, sc.object.pivot_y_m};
        rec.object.push_back({f.t_s, ob.x_m, ob.y_m, ob.theta_rad, f.frame_index});
        if (!res.has_object) res.first_theta_rad = ob.theta_rad;
        res.has_object = true;
        res.last_theta_rad = ob.theta_rad;
      }
      unsigned mask = 0;
      Mode mode = state.mode;
      if (!pos.empty() && (m.has_object || sc.object.kind == ObjectKind::none)) {
        const Command cmd = control(sc, m, state);
        mode = cmd.mode;
        mask = cmd.force_on ? kilobot::choose_lights(sc.kilobot, cmd.u_N, m.t_s) : 0u;
      }
      if (int(mask) != current_mask) {
        rec.lights.push_back({f.t_s, mask});
        current_mask = int(mask);
        ++res.light_changes;
      }
      const double sent = clock_s();
      rig.set_mask(std::uint8_t(mask));
      const double acked = clock_s();
      rows.push_back({f.t_s, f.received_s, sent, acked, mask, mode, f.robots.size()});
      lat_sum += acked - f.received_s;
      ++lat_n;
      res.latency_max_s = std::max(res.latency_max_s, acked - f.received_s);
      if (f.t_s - t_first >= duration_s) {
        res.reason = StopReason::kDuration;
        break;
      }
    }
  } catch (const Error& e) {
    res.reason = StopReason::kRigError;
    res.error = e.what();
  }
  rig.close();  // L 0, acknowledged (best effort when the rig is gone)
  if (current_mask > 0) rec.lights.push_back({std::max(t_last, rec.lights.empty() ? 0.0 : rec.lights.back().t_s), 0u});
  if (rec.lights.empty()) rec.lights.push_back({t_last, 0u});
  res.wall_s = clock_s();
  const auto& ts = tracker.stats();
  res.malformed = ts.malformed;
  res.late = ts.late;
  res.latency_mean_s = lat_n ? lat_sum / double(lat_n) : 0;
  res.input_summary = tracker.summary();

  write_recording(o.out, rec);
  std::string rl = "t_s,kind,text\n";
  {
    std::lock_guard lk(log_mu);
    res.commands = l_acks;
    for (const auto& e : log) rl += fmt::format("{:.6f},{},{}\n", e.t_s, to_string(e.kind), csv_field(e.text));
  }
  write_file_atomic(o.out + "/rig_log.csv", rl);
  std::string lp = "frame_t_s,received_s,sent_s,acked_s,mask,mode,n_robots\n";
  for (const auto& r : rows)
    lp += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{},{},{}\n", r.frame_t_s, r.received_s, r.sent_s, r.acked_s, r.mask,
                      gs::to_string(r.mode), r.n_robots);
  write_file_atomic(o.out + "/loop.csv", lp);
  (void)last_ack_s;
  return res;
}

}  // namespace gs::hardware
