// SPDX-License-Identifier: MIT
#include "core/recording.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/toml_parse.h"
#include "core/input_limits.h"
#include "core/kilobot.h"
#include "core/random.h"

namespace gs {
namespace {

std::string num(double x) { return fmt::format("{}", x); }

bool exists(const std::string& p) { return std::filesystem::exists(p); }

// Reads a TOML number or integer, with range checks; errors name file, line and key.
double toml_number(const toml::node& n, const std::string& file, const std::string& key, double lo, double hi) {
  double v;
  if (auto f = n.as_floating_point()) v = f->get();
  else if (auto i = n.as_integer()) v = double(i->get());
  else input_error(file, long(n.source().begin.line), key, "expected a number");
  if (!std::isfinite(v)) input_error(file, long(n.source().begin.line), key, "must be finite (found nan or inf)");
  if (v < lo || v > hi)
    input_error(file, long(n.source().begin.line), key, fmt::format("{} is out of range [{}, {}]", v, lo, hi));
  return v;
}

std::vector<double> toml_list(const toml::node& n, const std::string& file, const std::string& key) {
  auto* a = n.as_array();
  if (!a) input_error(file, long(n.source().begin.line), key, "expected an array of 8 numbers (N..NW)");
  std::vector<double> out;
  for (auto& e : *a) out.push_back(toml_number(e, file, key, -1e6, 1e6));
  if (out.size() != 8)
    input_error(file, long(n.source().begin.line), key, fmt::format("expected 8 values (N..NW), found {}", out.size()));
  return out;
}

}  // namespace

RecordingRig read_recording_rig(const std::string& path) {
  const std::string text = read_text_file(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(path + ": empty file (delete it to use the default rig, or give its keys)");
  const toml::table doc = parse_toml_text(text, path);
  RecordingRig r;
  std::set<std::string> known = {"table_width_m", "table_height_m",  "light_square_m", "light_height_m",
                                 "light_x_m",     "light_y_m",       "light_z_m",      "robot_radius_m",
                                 "camera_hz",     "object_length_m", "object_width_m", "camera"};
  for (auto& [k, n] : doc) {
    const std::string key(k.str());
    if (!known.count(key)) input_error(path, long(n.source().begin.line), key, "unknown key");
    if (key == "camera") {
      if (!n.is_table()) input_error(path, long(n.source().begin.line), key, "expected a [camera] table");
      r.camera = read_camera_table(*n.as_table(), path, long(n.source().begin.line));
    }
    if (key == "table_width_m") r.rig.table_width_m = toml_number(n, path, key, 0.01, 1e4);
    if (key == "table_height_m") r.rig.table_height_m = toml_number(n, path, key, 0.01, 1e4);
    if (key == "light_square_m") r.rig.light_square_m = toml_number(n, path, key, 0, 1e5);
    if (key == "light_height_m") r.rig.light_height_m = toml_number(n, path, key, 0, 1e5);
    if (key == "light_x_m") r.rig.light_x_m = toml_list(n, path, key);
    if (key == "light_y_m") r.rig.light_y_m = toml_list(n, path, key);
    if (key == "light_z_m") r.rig.light_z_m = toml_list(n, path, key);
    if (key == "robot_radius_m") r.robot_radius_m = toml_number(n, path, key, 1e-3, 10);
    if (key == "camera_hz") r.camera_hz = toml_number(n, path, key, 1e-3, 1e4);
    if (key == "object_length_m") r.object_length_m = toml_number(n, path, key, 0, 1e4);
    if (key == "object_width_m") r.object_width_m = toml_number(n, path, key, 0, 1e4);
  }
  const auto nx = r.rig.light_x_m.size();
  if (nx != r.rig.light_y_m.size() || nx != r.rig.light_z_m.size())
    input_error(path, 0, "light_x_m", "light_x_m, light_y_m and light_z_m must be given together");
  return r;
}

std::vector<LightChange> read_light_changes(const std::string& path) {
  std::vector<LightChange> lights;
  {
    CsvReader csv(path);
    csv.require_final_newline(true);
    const int ct = csv.require("t_s"), cm = csv.require("mask");
    double last_t = -std::numeric_limits<double>::infinity();
    while (csv.next()) {
      LightChange l;
      l.t_s = csv.number(ct);
      const std::int64_t m = csv.integer(cm);
      if (l.t_s < last_t)
        input_error(csv.path(), csv.line(), "t_s",
                    fmt::format("time goes backwards ({} after {})", num(l.t_s), num(last_t)));
      if (m < 0 || m > 255)
        input_error(csv.path(), csv.line(), "mask",
                    fmt::format("{} has unknown light bits: a mask is 0..255 (bit 0 = N ... bit 7 = NW)", m));
      l.mask = unsigned(m);
      l.line = long(csv.line());
      last_t = l.t_s;
      lights.push_back(l);
    }
    if (lights.empty()) input_error(csv.path(), 2, "", "no light changes: the file has a header but no rows");
  }
  return lights;
}

Recording read_recording(const std::string& dir) {
  if (!std::filesystem::is_directory(dir))
    throw Error(fmt::format("{}: not a recording folder (no such directory)", dir));
  Recording rec;
  for (const char* f : {"robots.csv", "lights.csv"})
    if (!exists(dir + "/" + f))
      throw Error(fmt::format("{}: missing {} (a recording needs robots.csv and lights.csv)", dir, f));

  {
    CsvReader csv(dir + "/robots.csv");
    csv.require_final_newline(true);
    const int ct = csv.require("t_s"), ci = csv.require("id"), cx = csv.require("x_m"), cy = csv.require("y_m");
    const int cth = csv.find("theta_rad"), cfr = csv.find("frame");
    rec.has_theta = cth >= 0;
    rec.has_frame = cfr >= 0;
    double last_t = -std::numeric_limits<double>::infinity();
    std::set<std::int64_t> frame_ids;
    while (csv.next()) {
      Detection d;
      d.t_s = csv.number(ct);
      const std::int64_t id = csv.integer(ci);
      d.x_m = csv.number(cx);
      d.y_m = csv.number(cy);
      if (cth >= 0) d.theta_rad = csv.number(cth);
      if (cfr >= 0) d.frame = long(csv.integer(cfr));
      if (d.t_s < last_t)
        input_error(csv.path(), csv.line(), "t_s",
                    fmt::format("time goes backwards ({} after {})", num(d.t_s), num(last_t)));
      if (d.t_s != last_t) frame_ids.clear();
      if (id < std::numeric_limits<int>::min() || id > std::numeric_limits<int>::max())
        input_error(csv.path(), csv.line(), "id", fmt::format("id {} is out of range", id));
      if (!frame_ids.insert(id).second)
        input_error(csv.path(), csv.line(), "id",
                    fmt::format("duplicate id {} in the frame at t_s = {}", id, num(d.t_s)));
      if (frame_ids.size() > std::size_t(kMaxRobots))
        input_error(csv.path(), csv.line(), "id",
                    fmt::format("more than {} robots in the frame at t_s = {} (the limit of robots in a scenario)",
                                kMaxRobots, num(d.t_s)));
      d.id = int(id);
      last_t = d.t_s;
      rec.robots.push_back(d);
    }
    if (rec.robots.empty()) input_error(csv.path(), 2, "", "no detections: the file has a header but no rows");
  }
  rec.lights = read_light_changes(dir + "/lights.csv");
  if (exists(dir + "/object.csv")) {
    CsvReader csv(dir + "/object.csv");
    csv.require_final_newline(true);
    const int ct = csv.require("t_s"), cx = csv.require("x_m"), cy = csv.require("y_m"), cth = csv.require("theta_rad");
    const int cfr = csv.find("frame");
    double last_t = -std::numeric_limits<double>::infinity();
    while (csv.next()) {
      ObjectSample o{csv.number(ct), csv.number(cx), csv.number(cy), csv.number(cth)};
      if (cfr >= 0) o.frame = long(csv.integer(cfr));
      if (o.t_s <= last_t)
        input_error(csv.path(), csv.line(), "t_s",
                    fmt::format("time must increase ({} after {})", num(o.t_s), num(last_t)));
      last_t = o.t_s;
      rec.object.push_back(o);
    }
  }
  if (exists(dir + "/rig.toml")) rec.rig = read_recording_rig(dir + "/rig.toml");
  return rec;
}

void write_recording(const std::string& dir, const Recording& rec) {
  make_dirs(dir);
  {
    AtomicFile f(dir + "/robots.csv");
    f.write(std::string(rec.has_theta ? "t_s,id,x_m,y_m,theta_rad" : "t_s,id,x_m,y_m") +
            (rec.has_frame ? ",frame\n" : "\n"));
    for (const auto& d : rec.robots) {
      if (rec.has_theta)
        fmt::print(f.stream(), "{},{},{},{},{}", num(d.t_s), d.id, num(d.x_m), num(d.y_m), num(d.theta_rad));
      else fmt::print(f.stream(), "{},{},{},{}", num(d.t_s), d.id, num(d.x_m), num(d.y_m));
      if (rec.has_frame) fmt::print(f.stream(), ",{}", d.frame);
      f.write("\n");
    }
    f.commit();
  }
  if (!rec.lights.empty()) {
    AtomicFile f(dir + "/lights.csv");
    fmt::print(f.stream(), "t_s,mask\n");
    for (const auto& l : rec.lights) fmt::print(f.stream(), "{},{}\n", num(l.t_s), l.mask);
    f.commit();
  }
  if (!rec.object.empty()) {
    AtomicFile f(dir + "/object.csv");
    f.write(rec.has_frame ? "t_s,x_m,y_m,theta_rad,frame\n" : "t_s,x_m,y_m,theta_rad\n");
    for (const auto& o : rec.object) {
      fmt::print(f.stream(), "{},{},{},{}", num(o.t_s), num(o.x_m), num(o.y_m), num(o.theta_rad));
      if (rec.has_frame) fmt::print(f.stream(), ",{}", o.frame);
      f.write("\n");
    }
    f.commit();
  }
  write_recording_rig(dir + "/rig.toml", rec.rig);
}

void write_recording_rig(const std::string& path, const RecordingRig& rig) {
  const auto lights = kilobot::light_positions(rig.rig);
  std::string xs, ys, zs;
  for (int k = 0; k < kilobot::kLightCount; ++k) {
    const char* sep = k ? ", " : "";
    xs += sep + num(lights[k].x_m);
    ys += sep + num(lights[k].y_m);
    zs += sep + num(lights[k].z_m);
  }
  write_file_atomic(
      path, fmt::format("# globalswarm recording rig: table frame, origin at the south-west corner, x east, y north.\n"
                        "# Lights in order N, NE, E, SE, S, SW, W, NW (mask bits 0..7).\n"
                        "table_width_m = {}\ntable_height_m = {}\nlight_x_m = [{}]\nlight_y_m = [{}]\n"
                        "light_z_m = [{}]\nrobot_radius_m = {}\ncamera_hz = {}\n{}",
                        num(rig.rig.table_width_m), num(rig.rig.table_height_m), xs, ys, zs, num(rig.robot_radius_m),
                        num(rig.camera_hz),
                        rig.object_length_m > 0 ? fmt::format("object_length_m = {}\nobject_width_m = {}\n",
                                                              num(rig.object_length_m), num(rig.object_width_m))
                                                : std::string()) +
                camera_table_toml(rig.camera));
}

namespace {

class Recorder : public RunObserver {
 public:
  Recorder(const Scenario& s, const RecordOptions& o) : opt_(o), rng_(o.seed ^ 0x7265636f7264ULL) {
    if (s.physics.input != RobotInput::lights)
      throw Error(
          "--record: the scenario must be in lights mode (physics.input = \"lights\"): a recording "
          "holds light masks");
    if (!(o.camera_hz > 0)) throw Error("--record-hz: must be positive");
    if (o.noise_m < 0 || o.object_noise_m < 0) throw Error("--record-noise: must not be negative");
    if (o.dropout < 0 || o.dropout >= 1) throw Error("--record-dropout: must be in [0, 1)");
    if (o.outliers < 0 || o.outliers >= 1) throw Error("--record-outliers: must be in [0, 1)");
    stride_ = std::max(1L, std::lround(1.0 / (o.camera_hz * s.physics.dt_s)));
    rec_.rig.rig = s.rig;
    rec_.rig.robot_radius_m = s.robots.radius_m;
    rec_.rig.camera_hz = 1.0 / (double(stride_) * s.physics.dt_s);
    half_length_ = s.object.length_m / 2;
    if (s.object.kind != ObjectKind::none) {
      rec_.rig.object_length_m = s.object.length_m;
      rec_.rig.object_width_m = s.object.width_m;
    }
  }
  void on_step(const World& w) override {
    if (w.light_mask() >= 0 && unsigned(w.light_mask()) != last_mask_) {
      last_mask_ = unsigned(w.light_mask());
      rec_.lights.push_back({w.time_s(), last_mask_});
    }
    if (w.step_index() % stride_ != 0) return;
    const double t = w.time_s();
    const auto& rig = rec_.rig.rig;
    auto pos = w.robot_positions();
    for (std::size_t i = 0; i < pos.size(); ++i) {
      if (opt_.dropout > 0 && uniform01(rng_) < opt_.dropout) continue;
      Detection d{t, int(i), pos[i].x, pos[i].y};
      if (opt_.outliers > 0 && uniform01(rng_) < opt_.outliers) {
        d.x_m = rig.table_width_m * uniform01(rng_);
        d.y_m = rig.table_height_m * uniform01(rng_);
      } else if (opt_.noise_m > 0) {
        d.x_m += opt_.noise_m * normal01(rng_);
        d.y_m += opt_.noise_m * normal01(rng_);
      }
      rec_.robots.push_back(d);
    }
    if (w.measurement().has_object) {
      const Pose p = w.measurement().object;
      ObjectSample o{t, p.x_m, p.y_m, p.theta_rad};
      if (opt_.object_noise_m > 0) {
        o.x_m += opt_.object_noise_m * normal01(rng_);
        o.y_m += opt_.object_noise_m * normal01(rng_);
        o.theta_rad += opt_.object_noise_m / half_length_ * normal01(rng_);
      }
      rec_.object.push_back(o);
    }
  }
  void on_finish(const World&) override { write_recording(opt_.dir, rec_); }

 private:
  RecordOptions opt_;
  std::mt19937_64 rng_;
  long stride_ = 1;
  double half_length_ = 1;
  unsigned last_mask_ = 1u << 30;
  Recording rec_;
};

}  // namespace

std::unique_ptr<RunObserver> make_recorder(const Scenario& s, const RecordOptions& opt) {
  return std::make_unique<Recorder>(s, opt);
}

}  // namespace gs
