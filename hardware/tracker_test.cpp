// SPDX-License-Identifier: MIT
#include "hardware/tracker.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"

namespace gs::hardware {
namespace {

using namespace std::chrono_literals;

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-trk-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path + "/" + name, std::ios::binary) << text;
    return path + "/" + name;
  }
};

std::vector<TrackerFrame> read_all(TrackerSource& src, double timeout_s = 2.0) {
  std::vector<TrackerFrame> frames;
  TrackerFrame f;
  for (int i = 0; i < 10000; ++i) {
    auto st = src.next(f, timeout_s);
    if (st == TrackerSource::Status::kFrame) frames.push_back(f);
    else break;
  }
  return frames;
}

TEST(Tracker, GroupsLinesIntoFramesFromAFile) {
  TempDir d;
  const std::string path = d.write("t.csv",
                                   "# overhead camera, 2 Hz\n"
                                   "t_s,id,x_m,y_m\n"
                                   "0.0,1,0.10,0.20\n"
                                   "0.0,2,-0.35,0.05\n"
                                   "0.0,door,0.0,-0.6,0.0\n"
                                   "\n"
                                   "0.5,1,0.12,0.21\r\n"
                                   "0.5,2,-0.33,0.04\n"
                                   "0.5,door,0.001,-0.59,0.0523\n"
                                   "1.0,2,-0.31,0.03\n");
  TrackerSource src(path);
  auto frames = read_all(src);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_DOUBLE_EQ(frames[0].t_s, 0.0);
  ASSERT_EQ(frames[0].robots.size(), 2u);
  EXPECT_EQ(frames[0].robots[1].id, 2);
  EXPECT_DOUBLE_EQ(frames[0].robots[1].x_m, -0.35);
  EXPECT_DOUBLE_EQ(frames[0].robots[1].y_m, 0.05);
  ASSERT_EQ(frames[0].objects.size(), 1u);
  EXPECT_EQ(frames[0].objects[0].name, "door");
  EXPECT_DOUBLE_EQ(frames[0].objects[0].y_m, -0.6);
  EXPECT_DOUBLE_EQ(frames[1].t_s, 0.5);
  EXPECT_DOUBLE_EQ(frames[1].robots[0].x_m, 0.12);
  EXPECT_DOUBLE_EQ(frames[1].objects[0].theta_rad, 0.0523);
  EXPECT_DOUBLE_EQ(frames[2].t_s, 1.0);
  EXPECT_EQ(frames[2].robots.size(), 1u);  // a robot the camera missed is simply absent
  EXPECT_TRUE(frames[2].objects.empty());
  EXPECT_EQ(src.stats().malformed, 0);
  EXPECT_EQ(src.stats().frames, 3);
  EXPECT_EQ(src.stats().lines, 10);
}

TEST(Tracker, SkipsAndCountsMalformedLinesWithoutStopping) {
  TempDir d;
  std::string text =
      "0.0,1,0.1,0.2\n"
      "0.0,2,0.3\n"            // too few fields
      "0.0,3,0.1,0.2,0.3\n"    // a robot with a theta
      "0.0,x,1,2\n"            // an object without theta
      "0.0,4,nan,0.2\n"        // not finite
      "0.0,5,1e999,0.2\n"      // overflow
      "abc,6,0.1,0.2\n"        // bad time
      "0.0,7,0.1,0.2junk\n"    // trailing garbage
      "0.0,8,,0.2\n"           // empty cell
      "0.0,1.5,0.1,0.2,0\n"    // a number is not an object name
      "0.0,9,0.1,0.2,0,0,0\n"  // far too many fields
      "0.0,10,0.1\x01,0.2\n"   // control character
      "0.5,1,0.15,0.25\n";
  text += std::string(20000, '7') + "\n";  // over the line bound
  text += "1.0,1,0.2,0.3\n";
  TrackerSource src(d.write("bad.csv", text));
  auto frames = read_all(src);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].robots.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[1].robots[0].x_m, 0.15);
  EXPECT_DOUBLE_EQ(frames[2].robots[0].y_m, 0.3);
  EXPECT_EQ(src.stats().malformed, 12);
  EXPECT_EQ(src.stats().too_long, 1);
  EXPECT_EQ(src.stats().first_bad_line, 2);
}

TEST(Tracker, ToleratesLateDuplicateAndDroppedFrames) {
  TempDir d;
  TrackerOptions o;
  o.expected_period_s = 0.1;
  TrackerSource src(d.write("late.csv",
                            "0.0,1,0.0,0.0\n"
                            "0.1,1,0.01,0.0\n"
                            "0.1,1,0.02,0.0\n"  // duplicate id: the last one wins
                            "0.05,1,9,9\n"      // late
                            "0.4,1,0.05,0.0\n"  // 0.2 and 0.3 were dropped
                            "0.1,2,9,9\n"       // very late
                            "0.5,1,0.06,0.0\n"),
                    o);
  auto frames = read_all(src);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_DOUBLE_EQ(frames[1].robots.at(0).x_m, 0.02);
  EXPECT_DOUBLE_EQ(frames[2].t_s, 0.4);
  EXPECT_EQ(src.stats().late, 2);
  EXPECT_EQ(src.stats().duplicates, 1);
  EXPECT_EQ(src.stats().gaps, 2);
  EXPECT_EQ(src.stats().malformed, 0);
}

// The frame at 10.0 comes out while the writer is still holding back the next line: it was
// completed by the silence, not by the later time stamp. The writer waits (bounded) for the reader
// at each step, so that the order does not depend on how quickly either thread runs.
TEST(Tracker, ReadsAFifoLiveAndFlushesTheLastFrameOnSilence) {
  TempDir d;
  const std::string fifo = d.path + "/cam";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  TrackerOptions o;
  o.frame_flush_s = 0.05;
  TrackerSource src(fifo, o);  // opens before the writer exists
  std::atomic<int> reader_step{0};
  auto wait_reader = [&](int step) {
    const auto t0 = std::chrono::steady_clock::now();
    while (reader_step.load() < step && std::chrono::steady_clock::now() - t0 < 30s) std::this_thread::sleep_for(1ms);
  };
  std::atomic<bool> second_written{false};
  std::thread writer([&] {
    std::ofstream w(fifo);
    w << "10.0,1,0.5,0.5\n10.0,2,0.6,0.5\n" << std::flush;
    wait_reader(1);  // the first frame is out before 10.2 is written
    second_written = true;
    w << "10.2,1,0.51,0.5\n" << std::flush;
    wait_reader(2);  // open until the reader has seen it idle
  });
  TrackerFrame f;
  ASSERT_EQ(src.next(f, 10.0), TrackerSource::Status::kFrame);
  EXPECT_FALSE(second_written.load());  // flushed by silence, not held until 10.2 arrived
  reader_step = 1;
  EXPECT_DOUBLE_EQ(f.t_s, 10.0);
  EXPECT_EQ(f.robots.size(), 2u);
  ASSERT_EQ(src.next(f, 10.0), TrackerSource::Status::kFrame);
  EXPECT_DOUBLE_EQ(f.t_s, 10.2);
  EXPECT_EQ(src.next(f, 0.05), TrackerSource::Status::kTimeout);  // the writer is still there
  reader_step = 2;
  writer.join();
  EXPECT_EQ(src.next(f, 10.0), TrackerSource::Status::kEnd);
}

// A caller that was busy longer than frame_flush_s must not cut a frame whose rest is already
// waiting in the pipe (the closed loop is away while it sends a light command).
TEST(Tracker, ABusyCallerDoesNotCutAFrameInTwo) {
  TempDir d;
  const std::string fifo = d.path + "/cam";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  TrackerOptions o;
  o.frame_flush_s = 0.03;
  TrackerSource src(fifo, o);
  std::ofstream w;
  std::atomic<bool> opened{false};
  std::thread opener([&] {
    w.open(fifo);
    opened = true;
  });
  TrackerFrame f;
  for (int i = 0; i < 5000 && !opened.load(); ++i) src.next(f, 0.002);  // at most about 10 s
  opener.join();
  ASSERT_TRUE(w.is_open());
  w << "5.0,1,0.5,0.5\n" << std::flush;
  EXPECT_EQ(src.next(f, 0.01), TrackerSource::Status::kTimeout);  // robot 1 read; the frame is open
  w << "5.0,2,0.6,0.5\n" << std::flush;
  std::this_thread::sleep_for(80ms);  // the caller is away for longer than frame_flush_s
  ASSERT_EQ(src.next(f, 1.0), TrackerSource::Status::kFrame);
  EXPECT_DOUBLE_EQ(f.t_s, 5.0);
  EXPECT_EQ(f.robots.size(), 2u);
  EXPECT_EQ(src.stats().late, 0);
  w.close();
  EXPECT_EQ(src.next(f, 1.0), TrackerSource::Status::kEnd);
}

TEST(Tracker, ReadsFromTcpOnLocalhost) {
  int srv = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(srv, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;  // any free port
  ASSERT_EQ(::bind(srv, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(srv, 1), 0);
  socklen_t len = sizeof a;
  ::getsockname(srv, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  std::thread server([srv] {
    timeval tv{2, 0};
    ::setsockopt(srv, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    int c = ::accept(srv, nullptr, nullptr);
    if (c < 0) return;
    // Sent in pieces that cut lines in the middle.
    const char* parts[] = {"0.00,1,0.25,-0.1", "0\n0.00,obj", "ect,0.0,0.1,1.5707\n0.04,1,0.26,-0.1\n",
                           "0.08,1,0.27,-0.10\n"};
    for (const char* p : parts) {
      (void)!::write(c, p, std::strlen(p));
      std::this_thread::sleep_for(10ms);
    }
    ::close(c);
  });
  TrackerSource src("tcp://127.0.0.1:" + std::to_string(port));
  auto frames = read_all(src);
  server.join();
  ::close(srv);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_DOUBLE_EQ(frames[0].robots.at(0).y_m, -0.10);
  EXPECT_EQ(frames[0].objects.at(0).name, "object");
  EXPECT_DOUBLE_EQ(frames[0].objects.at(0).theta_rad, 1.5707);
  EXPECT_DOUBLE_EQ(frames[2].t_s, 0.08);
  EXPECT_DOUBLE_EQ(frames[2].robots.at(0).x_m, 0.27);
  EXPECT_EQ(src.stats().malformed, 0);
}

TEST(Tracker, RefusesOtherHostsAndReportsErrors) {
  EXPECT_THROW(TrackerSource("tcp://10.1.2.3:5000"), gs::Error);
  EXPECT_THROW(TrackerSource("tcp://example.org:5000"), gs::Error);
  EXPECT_THROW(TrackerSource("tcp://127.0.0.1:0"), gs::Error);
  EXPECT_THROW(TrackerSource("tcp://127.0.0.1"), gs::Error);
  EXPECT_THROW(TrackerSource("/nonexistent/tracker.csv"), gs::Error);
  EXPECT_THROW(TrackerSource("/tmp"), gs::Error);  // a directory
  // A free port on localhost: connection refused, quickly.
  int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(s);
  try {
    TrackerSource src("tcp://127.0.0.1:" + std::to_string(port));
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos) << e.what();
  }
}

TEST(Tracker, ParseLineDirectly) {
  TrackerSource::Parsed p;
  ASSERT_TRUE(TrackerSource::parse_line("12.5, 42, 0.75, -0.5", p));
  EXPECT_FALSE(p.is_object);
  EXPECT_DOUBLE_EQ(p.t_s, 12.5);
  EXPECT_EQ(p.robot.id, 42);
  EXPECT_DOUBLE_EQ(p.robot.x_m, 0.75);
  EXPECT_DOUBLE_EQ(p.robot.y_m, -0.5);
  ASSERT_TRUE(TrackerSource::parse_line("3,door,0.1,0.2,-3.1", p));
  EXPECT_TRUE(p.is_object);
  EXPECT_EQ(p.object.name, "door");
  EXPECT_DOUBLE_EQ(p.object.theta_rad, -3.1);
  ASSERT_TRUE(TrackerSource::parse_line("t_s,object,x_m,y_m,theta_rad", p));
  EXPECT_TRUE(p.is_header);
  EXPECT_FALSE(TrackerSource::parse_line("3,do or,0.1,0.2,1", p));
  EXPECT_FALSE(TrackerSource::parse_line("", p));
}

}  // namespace
}  // namespace gs::hardware
