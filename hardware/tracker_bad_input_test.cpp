// SPDX-License-Identifier: MIT
// The bad-input catalogue for tracker streams. A live camera stream must not stop a
// run, so a malformed line is skipped and counted (hardware/tracker.h); what the catalogue
// checks is that every kind is skipped, the good frames around it survive, the counters say
// what happened, and the first skipped line is explained: "FILE:LINE: field 'F': reason".
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "hardware/tracker.h"

namespace gs::hardware {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* name;
  std::string bad;  // inserted between a good frame at t = 0 and one at t = 1
  long malformed = 1, too_long = 0, late = 0, duplicates = 0;
  int frames = 2;                   // frames handed out
  std::vector<std::string> reason;  // substrings of first_bad_reason ("@" = the file)
};

std::string dir() {
  static const std::string d = [] {
    auto p = fs::temp_directory_path() / ("gs_trkbad_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p.string();
  }();
  return d;
}

std::string garbage(std::size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::string s(n, ' ');
  for (auto& c : s) {
    c = char(g() & 0xff);
    if (c == '\n') c = 'x';
  }
  return s;
}

struct Result {
  TrackerStats stats;
  std::vector<TrackerFrame> frames;
  bool ended = false;  ///< the source reached the end of the file (not the deadline)
};

Result read_all(const std::string& path, std::size_t max_line = 4096) {
  TrackerOptions o;
  o.max_line_bytes = max_line;
  o.frame_flush_s = 0.05;
  TrackerSource src(path, o);
  Result r;
  TrackerFrame f;
  // A file source ends with kEnd; kTimeout only means the 1 GB line is still streaming through
  // (about 10 s in a Release build on a loaded 2-core machine). The deadline only stops a hang.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(600);
  for (;;) {
    const auto st = src.next(f, 1.0);
    if (st == TrackerSource::Status::kFrame) r.frames.push_back(f);
    if (st == TrackerSource::Status::kEnd) r.ended = true;
    if (r.ended || std::chrono::steady_clock::now() > deadline) break;
  }
  r.stats = src.stats();
  return r;
}

TEST(TrackerBadInput, Catalogue) {
  const std::string head = "t_s,id,x_m,y_m\n0.0,1,0.10,0.20\n0.0,door,0.0,-0.6,0.0\n";  // line 3 is the last good one
  const std::string tail = "\n1.0,1,0.11,0.21\n";
  const std::vector<Case> cases = {
      // truncated lines
      {"cut_in_fields", "0.5,1,0.1", 1, 0, 0, 0, 2, {"@:4:", "3 fields"}},
      {"cut_in_number", "0.5,1,0.1,", 1, 0, 0, 0, 2, {"@:4:", "field 'y_m'", "expected a finite number, found ''"}},
      {"cut_after_time", "0.5", 1, 0, 0, 0, 2, {"@:4:", "1 field"}},
      // wrong types
      {"time_text", "noon,1,0.1,0.2", 1, 0, 0, 0, 2, {"@:4:", "field 't_s'", "found 'noon'"}},
      {"x_text", "0.5,1,left,0.2", 1, 0, 0, 0, 2, {"@:4:", "field 'x_m'", "found 'left'"}},
      {"id_fraction", "0.5,1.5,0.1,0.2", 1, 0, 0, 0, 2, {"@:4:", "field 'id'", "found '1.5'"}},
      {"name_number", "0.5,2.5,0.1,0.2,0.3", 1, 0, 0, 0, 2, {"@:4:", "field 'name'", "is a number"}},
      {"name_symbols", "0.5,do or,0.1,0.2,0.3", 1, 0, 0, 0, 2, {"@:4:", "field 'name'", "not a name"}},
      {"robot_five_fields", "0.5,3,0.1,0.2,0.3", 1, 0, 0, 0, 2, {"@:4:", "field 'id'", "4 fields, found 5"}},
      {"too_many_fields", "0.5,3,0.1,0.2,0.3,0.4", 1, 0, 0, 0, 2, {"@:4:", "6 fields"}},
      // NaN and infinity
      {"x_nan", "0.5,1,nan,0.2", 1, 0, 0, 0, 2, {"@:4:", "field 'x_m'", "found 'nan'"}},
      {"t_inf", "inf,1,0.1,0.2", 1, 0, 0, 0, 2, {"@:4:", "field 't_s'", "found 'inf'"}},
      {"theta_nan", "0.5,door,0.1,0.2,-nan", 1, 0, 0, 0, 2, {"@:4:", "field 'theta_rad'", "found '-nan'"}},
      {"y_overflow", "0.5,1,0.1,1e400", 1, 0, 0, 0, 2, {"@:4:", "field 'y_m'", "found '1e400'"}},
      // negative sizes / ids: a negative id is a valid integer id (the tracker's own numbering)
      {"negative_id", "0.5,-7,0.1,0.2", 0, 0, 0, 0, 3, {}},
      // robot counts of 0: an object-only frame is a frame; no robots at all is not an error
      {"frame_without_robots", "0.5,door,0.1,0.2,0.3", 0, 0, 0, 0, 3, {}},
      // times going backwards: skipped as late, never fatal
      {"time_backwards", "1.0,2,0.1,0.2\n0.5,1,0.1,0.2", 0, 0, 1, 0, 2, {}},
      {"time_before_emitted", "0.5,1,0.1,0.2\n0.2,1,0.1,0.2", 0, 0, 1, 0, 3, {}},
      // duplicate ids in one frame: counted, the last one wins
      {"duplicate_id", "0.5,1,0.1,0.2\n0.5,1,0.3,0.4", 0, 0, 0, 1, 3, {}},
      {"duplicate_object", "0.5,door,0.1,0.2,0\n0.5,door,0.1,0.2,0", 0, 0, 0, 1, 3, {}},
      // binary garbage
      {"nul_byte", std::string("0.5,1,0.1\0,0.2", 14), 1, 0, 0, 0, 2, {"@:4:", "binary data (NUL byte)"}},
      {"control_byte",
       "0.5,1,\x01"
       "0.1,0.2",
       1,
       0,
       0,
       0,
       2,
       {"@:4:", "binary data"}},
      {"high_bytes", garbage(300, 11), 1, 0, 0, 0, 2, {"@:4:"}},
      // an over-long line (the tracker's limit, 4096 bytes by default)
      {"long_line", "0.5,1,0.1," + std::string(5000, '2'), 1, 1, 0, 0, 2, {"@:4:", "line longer than 4096 bytes"}},
  };
  for (const auto& c : cases) {
    const std::string path = dir() + "/" + c.name + ".csv";
    std::ofstream(path, std::ios::binary) << head << c.bad << tail;
    const Result r = read_all(path);
    EXPECT_EQ(r.stats.malformed, c.malformed) << c.name;
    EXPECT_EQ(r.stats.too_long, c.too_long) << c.name;
    EXPECT_EQ(r.stats.late, c.late) << c.name;
    EXPECT_EQ(r.stats.duplicates, c.duplicates) << c.name;
    ASSERT_EQ(int(r.frames.size()), c.frames) << c.name;
    // The good frames around the bad line are intact.
    EXPECT_EQ(r.frames.front().t_s, 0.0) << c.name;
    ASSERT_EQ(r.frames.front().robots.size(), 1u) << c.name;
    EXPECT_EQ(r.frames.front().robots[0].x_m, 0.10) << c.name;
    EXPECT_EQ(r.frames.back().t_s, 1.0) << c.name;
    if (c.malformed) {
      EXPECT_EQ(r.stats.first_bad_line, 4) << c.name;
      for (std::string s : c.reason) {
        if (s.rfind("@", 0) == 0) s = path + s.substr(1);
        EXPECT_NE(r.stats.first_bad_reason.find(s), std::string::npos)
            << c.name << ": '" << s << "' not in: " << r.stats.first_bad_reason;
      }
    } else {
      EXPECT_EQ(r.stats.first_bad_reason, "") << c.name;
    }
  }
}

TEST(TrackerBadInput, EmptyAndGarbageFiles) {
  const std::string empty = dir() + "/empty.csv";
  std::ofstream(empty, std::ios::binary) << "";
  Result r = read_all(empty);
  EXPECT_TRUE(r.frames.empty());
  EXPECT_EQ(r.stats.lines, 0);
  const std::string junk = dir() + "/junk.bin";
  std::ofstream(junk, std::ios::binary) << garbage(100000, 5) << "\n" << garbage(100, 6);
  r = read_all(junk);
  EXPECT_TRUE(r.frames.empty());
  EXPECT_EQ(r.stats.malformed, 2);
  EXPECT_EQ(r.stats.first_bad_line, 1);
  EXPECT_NE(r.stats.first_bad_reason.find(junk + ":1:"), std::string::npos) << r.stats.first_bad_reason;
  EXPECT_THROW(TrackerSource(dir() + "/no-such-file.csv"), gs::Error);
}

// A 1 GB line (a sparse file: NUL bytes, no line feed until the end) streams through in bounded
// memory: it is skipped and counted, and the frame after it is read.
TEST(TrackerBadInput, OneGigabyteLineIsSkippedInBoundedMemory) {
  const std::string path = dir() + "/sparse_1gb.csv";
  {
    const std::string head = "0.0,1,0.1,0.2\n0.5,1,";
    int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::write(fd, head.data(), head.size()), ssize_t(head.size()));
    ASSERT_EQ(::lseek(fd, off_t(1) << 30, SEEK_SET), off_t(1) << 30);
    const std::string end = "\n1.0,1,0.3,0.4\n";
    ASSERT_EQ(::write(fd, end.data(), end.size()), ssize_t(end.size()));
    ::close(fd);
  }
  const Result r = read_all(path);
  fs::remove(path);
  EXPECT_TRUE(r.ended);  // read through to the end, not stuck in the line
  EXPECT_EQ(r.stats.too_long, 1);
  EXPECT_EQ(r.stats.malformed, 1);
  EXPECT_EQ(r.stats.first_bad_line, 2);
  EXPECT_NE(r.stats.first_bad_reason.find("line longer than 4096 bytes"), std::string::npos)
      << r.stats.first_bad_reason;
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[1].t_s, 1.0);
  EXPECT_EQ(r.frames[1].robots.at(0).x_m, 0.3);
}

}  // namespace
}  // namespace gs::hardware
