// SPDX-License-Identifier: MIT
// The bad-input catalogue for recordings: robots.csv, lights.csv, object.csv and
// rig.toml, each malformed in every way of the catalogue, must be refused with gs::Error whose
// message holds the file, the line, the field (column or key) and the reason.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/recording.h"
#include "core/testing/bad_input.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

const char* kRobots = "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.5\n0.1,0,0.5,0.51\n";
const char* kLights = "t_s,mask\n0,1\n5,16\n";
const char* kObject = "t_s,x_m,y_m,theta_rad\n0,0.7,0.6,0.1\n0.1,0.71,0.6,0.11\n";
const char* kRig = "table_width_m = 1.5\ncamera_hz = 10\n";

using test::garbage;
using test::put;

// A complete, valid recording folder named `name`.
std::string folder(const std::string& name) {
  static const std::string root = test::temp_dir("recbad");
  const auto d = fs::path(root) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  put((d / "robots.csv").string(), kRobots);
  put((d / "lights.csv").string(), kLights);
  put((d / "object.csv").string(), kObject);
  put((d / "rig.toml").string(), kRig);
  return d.string();
}

void expect_refused(const std::string& dir, const std::string& file_path, const std::vector<std::string>& expected,
                    const std::string& name) {
  test::expect_refused([&] { read_recording(dir); }, file_path, expected, name, 10.0);
}

// Lets a FIFO writer still waiting in open() go on (to EPIPE) if the reader never opened it.
void unblock(const std::string& fifo) {
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  if (fd >= 0) ::close(fd);
}

// n robots in the one frame at t = 0.
std::string big_frame(int n) {
  std::string s = "t_s,id,x_m,y_m\n";
  s.reserve(std::size_t(n) * 16);
  for (int i = 0; i < n; ++i) s += "0," + std::to_string(i) + ",0.5,0.5\n";
  return s;
}

TEST(RecordingBadInput, Catalogue) {
  const std::vector<test::BadInput> cases = {
      // the valid folder itself is read (checked below); every case breaks one file
      // truncated files
      {"robots_cut_in_row", "robots.csv", "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6", {"@:3:", "cut off", "truncated"}},
      {"robots_short_row",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6\n",
       {"@:3:", "expected 4 cells, found 3"}},
      {"robots_cut_in_number",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.",
       {"@:3:", "cut off", "truncated"}},
      {"lights_cut", "lights.csv", "t_s,mask\n0,1\n5,1", {"@:3:", "cut off", "truncated"}},
      {"object_cut", "object.csv", "t_s,x_m,y_m,theta_rad\n0,0.7,0.6,0.1\n0.1,0.71", {"@:3:", "cut off"}},
      {"robots_header_cut", "robots.csv", "t_s,id,x_", {"@:1:", "missing column 'x_m'"}},
      {"rig_cut", "rig.toml", "table_width_m = 1.5\ncamera_hz = ", {"@:2:", "field 'camera_hz'"}},
      // wrong types
      {"robots_id_text",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,zero,0.5,0.5\n",
       {"@:2:", "field 'id'", "expected an integer, found 'zero'"}},
      {"robots_id_fraction",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,1.5,0.5,0.5\n",
       {"@:2:", "field 'id'", "expected an integer"}},
      {"robots_x_text",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,left,0.5\n",
       {"@:2:", "field 'x_m'", "expected a finite number, found 'left'"}},
      {"robots_empty_cell",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,,0.5\n",
       {"@:2:", "field 'x_m'", "expected a finite number"}},
      {"lights_mask_text", "lights.csv", "t_s,mask\n0,north\n", {"@:2:", "field 'mask'", "expected an integer"}},
      {"lights_mask_hex", "lights.csv", "t_s,mask\n0,0x10\n", {"@:2:", "field 'mask'", "expected an integer"}},
      {"lights_mask_range", "lights.csv", "t_s,mask\n0,1\n1,256\n", {"@:3:", "field 'mask'", "unknown light bits"}},
      {"rig_type", "rig.toml", "camera_hz = \"ten\"\n", {"@:1:", "field 'camera_hz'", "expected a number"}},
      {"rig_list_type",
       "rig.toml",
       "light_x_m = 3.0\n",
       {"@:1:", "field 'light_x_m'", "expected an array of 8 numbers"}},
      {"rig_list_short", "rig.toml", "light_x_m = [1, 2, 3]\n", {"@:1:", "field 'light_x_m'", "expected 8 values"}},
      {"rig_unknown",
       "rig.toml",
       "table_width_m = 1.5\ncamera_fps = 10\n",
       {"@:2:", "field 'camera_fps'", "unknown key"}},
      // NaN and infinity
      {"robots_nan",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0.1,0,nan,0.5\n",
       {"@:3:", "field 'x_m'", "finite number, found 'nan'"}},
      {"robots_inf", "robots.csv", "t_s,id,x_m,y_m\n0,0,0.5,inf\n", {"@:2:", "field 'y_m'", "found 'inf'"}},
      {"robots_overflow", "robots.csv", "t_s,id,x_m,y_m\n0,0,1e999,0.5\n", {"@:2:", "field 'x_m'", "found '1e999'"}},
      {"robots_t_nan", "robots.csv", "t_s,id,x_m,y_m\nNaN,0,0.5,0.5\n", {"@:2:", "field 't_s'", "found 'NaN'"}},
      {"lights_t_inf", "lights.csv", "t_s,mask\n-inf,1\n", {"@:2:", "field 't_s'", "found '-inf'"}},
      {"object_theta_nan",
       "object.csv",
       "t_s,x_m,y_m,theta_rad\n0,0.7,0.6,nan\n",
       {"@:2:", "field 'theta_rad'", "found 'nan'"}},
      {"rig_nan", "rig.toml", "robot_radius_m = nan\n", {"@:1:", "field 'robot_radius_m'", "must be finite"}},
      {"rig_inf", "rig.toml", "camera_hz = inf\n", {"@:1:", "field 'camera_hz'", "must be finite"}},
      // negative sizes
      {"rig_radius_negative",
       "rig.toml",
       "robot_radius_m = -0.0165\n",
       {"@:1:", "field 'robot_radius_m'", "out of range"}},
      {"rig_table_negative", "rig.toml", "table_width_m = -1.5\n", {"@:1:", "field 'table_width_m'", "out of range"}},
      {"rig_object_negative",
       "rig.toml",
       "object_length_m = -0.9\n",
       {"@:1:", "field 'object_length_m'", "out of range"}},
      {"rig_camera_zero", "rig.toml", "camera_hz = 0\n", {"@:1:", "field 'camera_hz'", "out of range"}},
      // robot counts of 0 and more than the limit in one frame
      {"robots_none", "robots.csv", "t_s,id,x_m,y_m\n", {"@:2:", "no detections"}},
      {"robots_over_limit",
       "robots.csv",
       big_frame(kMaxRobots + 1),
       {"@:" + std::to_string(kMaxRobots + 2) + ":", "field 'id'", "more than 200000 robots in the frame", "limit"}},
      {"lights_none", "lights.csv", "t_s,mask\n", {"@:2:", "no light changes"}},
      // times going backwards
      {"robots_backwards",
       "robots.csv",
       "t_s,id,x_m,y_m\n0.2,0,0.5,0.5\n0.1,0,0.5,0.5\n",
       {"@:3:", "field 't_s'", "time goes backwards (0.1 after 0.2)"}},
      {"lights_backwards", "lights.csv", "t_s,mask\n1,1\n0.5,2\n", {"@:3:", "field 't_s'", "time goes backwards"}},
      {"object_backwards",
       "object.csv",
       "t_s,x_m,y_m,theta_rad\n0.1,0.7,0.6,0\n0.1,0.7,0.6,0\n",
       {"@:3:", "field 't_s'", "time must increase"}},
      // duplicate ids in one frame
      {"robots_duplicate",
       "robots.csv",
       "t_s,id,x_m,y_m\n0,0,0.5,0.5\n0,1,0.6,0.5\n0,0,0.7,0.5\n",
       {"@:4:", "field 'id'", "duplicate id 0 in the frame at t_s = 0"}},
      {"rig_duplicate_key", "rig.toml", "camera_hz = 10\ncamera_hz = 12\n", {"@:2:", "camera_hz"}},
      // binary garbage
      {"robots_nul", "robots.csv", std::string("t_s,id,x_m,y_m\n0,0,0.5\0,0.5\n", 27), {"@:2:", "NUL byte"}},
      {"robots_garbage", "robots.csv", garbage(5000, 3, 5000 / 3), {"@:"}},
      {"lights_garbage", "lights.csv", garbage(5000, 4), {"@:1:", "missing column"}},
      {"rig_garbage", "rig.toml", garbage(5000, 5, 5000 / 3), {"@:", "NUL byte"}},
      {"rig_garbage_no_nul", "rig.toml", garbage(5000, 6), {"@:"}},
      // empty files
      {"robots_empty", "robots.csv", "", {"@:", "empty file (no header line)"}},
      {"lights_empty", "lights.csv", "", {"@:", "empty file"}},
      {"object_empty", "object.csv", "", {"@:", "empty file"}},
      {"rig_empty", "rig.toml", "", {"@:", "empty file"}},
  };
  {
    const std::string d = folder("valid");
    Recording r = read_recording(d);
    ASSERT_EQ(r.robots.size(), 3u);
    ASSERT_EQ(r.object.size(), 2u);
  }
  for (const auto& c : cases) {
    const std::string d = folder(c.name);
    const std::string path = put(d + "/" + c.file, c.text);
    expect_refused(d, path, c.expected, c.name);
  }
}

// Lines far over the 1 MiB limit are refused while being read: a generated 3 MiB line, and a
// sparse 1 GB file of which only the first megabyte is ever read.
TEST(RecordingBadInput, HugeLinesAreRefusedWhileReading) {
  {
    const std::string d = folder("long_line");
    const std::string path = put(d + "/robots.csv", "t_s,id,x_m,y_m\n0,0,0.5," + std::string(3 << 20, '5') + "\n");
    expect_refused(d, path, {path + ":2:", "line longer than 1048576 bytes"}, "long_line");
  }
  {
    const std::string d = folder("long_header");
    const std::string path = put(d + "/lights.csv", "t_s,mask" + std::string(3 << 20, 'k'));
    expect_refused(d, path, {path + ":1:", "line longer than 1048576 bytes"}, "long_header");
  }
  const std::string d = folder("sparse");
  // A hole of 1 GB of NUL bytes between the row's start and its end.
  const std::string path = test::put_sparse(d + "/robots.csv", "t_s,id,x_m,y_m\n0,0,0.5,", (1LL << 30) + 2, "1\n");
  expect_refused(d, path, {path + ":2:", "NUL byte"}, "sparse_nul");
  // 1 GB of printable text cannot be made sparse: a FIFO that a writer fills lazily stands in
  // for it. The reader must stop at its limit, not wait for the end (nor hold it in memory).
  std::signal(SIGPIPE, SIG_IGN);  // the writer sees EPIPE when the reader gives up
  // Replaces `file` of a fresh folder `name` by a FIFO fed `head` and then up to 1 GB of `fill`.
  auto refused_from_fifo = [](const std::string& name, const std::string& file, const std::string& head, char fill,
                              const std::vector<std::string>& expected) {
    const std::string f = folder(name);
    const std::string fifo = f + "/" + file;
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::thread w([fifo, head, fill] {
      int fd = ::open(fifo.c_str(), O_WRONLY);
      if (fd < 0) return;
      (void)!::write(fd, head.data(), head.size());
      const std::string chunk(64 * 1024, fill);
      for (long sent = 0; sent < (1L << 30);) {
        const ssize_t n = ::write(fd, chunk.data(), chunk.size());
        if (n <= 0) break;
        sent += n;
      }
      ::close(fd);
    });
    expect_refused(f, fifo, expected, name);
    unblock(fifo);
    w.join();
  };
  refused_from_fifo("fifo_csv", "robots.csv", "t_s,id,x_m,y_m\n0,0,0.5,", '7',
                    {"@:2:", "line longer than 1048576 bytes"});
  refused_from_fifo("fifo_toml", "rig.toml", "camera_hz = 10\n# ", 'c', {"@:", "larger than the 4194304 byte limit"});
}

}  // namespace
}  // namespace gs
