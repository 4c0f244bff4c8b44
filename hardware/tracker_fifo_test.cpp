// SPDX-License-Identifier: MIT
// TrackerFifo: frames through a named pipe to a TrackerSource; readers that come late, go away or
// cannot keep up.
#include "hardware/tracker_fifo.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "hardware/tracker.h"

namespace gs::hardware {
namespace {

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/gs-fifo-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

TrackerFrame frame_at(double t, int robots) {
  TrackerFrame f;
  f.t_s = t;
  for (int id = 0; id < robots; ++id) f.robots.push_back({id, 0.01 * id + t, 0.5});
  f.objects.push_back({"door", 0.4, 0.6, 0.1 * t});
  return f;
}

bool is_fifo(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

TEST(TrackerFifo, PublishesFramesToATrackerSourceAndRemovesItsFifo) {
  TempDir d;
  const std::string path = d.path + "/cam";
  {
    TrackerFifo fifo(path);
    EXPECT_TRUE(is_fifo(path));
    EXPECT_EQ(fifo.spec(), path);
    fifo.publish(frame_at(0.0, 3));  // nobody reading yet: not sent, never blocks
    EXPECT_EQ(fifo.readers(), 0);
    TrackerOptions o;
    o.frame_flush_s = 0.03;
    TrackerSource src(path, o);
    fifo.poll_accept();
    EXPECT_EQ(fifo.readers(), 1);
    for (int k = 1; k <= 5; ++k) {
      fifo.publish(frame_at(0.1 * k, 3));
      TrackerFrame r;
      ASSERT_EQ(src.next(r, 10.0), TrackerSource::Status::kFrame) << k;
      EXPECT_NEAR(r.t_s, 0.1 * k, 1e-9);
      ASSERT_EQ(r.robots.size(), 3u);
      EXPECT_NEAR(r.robots[2].x_m, 0.02 + 0.1 * k, 1e-5);
      ASSERT_EQ(r.objects.size(), 1u);
      EXPECT_NEAR(r.objects[0].theta_rad, 0.01 * k, 1e-5);
    }
    EXPECT_EQ(src.stats().malformed, 0);
    EXPECT_EQ(fifo.frames_dropped(), 0);
  }
  EXPECT_FALSE(std::filesystem::exists(path));  // it made the FIFO, so it removed it
}

TEST(TrackerFifo, UsesAnExistingFifoAndRefusesOtherFiles) {
  TempDir d;
  const std::string path = d.path + "/cam";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  { TrackerFifo fifo(path); }
  EXPECT_TRUE(is_fifo(path));  // not made by it: left in place
  const std::string file = d.path + "/plain";
  std::ofstream(file) << "x\n";
  try {
    TrackerFifo fifo(file);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a FIFO"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TrackerFifo(d.path + "/no/such/dir/cam"), Error);
}

TEST(TrackerFifo, AReaderThatGoesAwayIsDroppedWithoutSigpipeAndANewOneIsServed) {
  TempDir d;
  const std::string path = d.path + "/cam";
  TrackerFifo fifo(path);
  {
    TrackerSource src(path);
    fifo.publish(frame_at(0.1, 2));
    EXPECT_EQ(fifo.readers(), 1);
  }
  // The reader closed its end: the next write gets EPIPE, which must not kill this process.
  fifo.publish(frame_at(0.2, 2));
  EXPECT_EQ(fifo.readers(), 0);
  sigset_t pending;
  sigpending(&pending);
  EXPECT_EQ(sigismember(&pending, SIGPIPE), 0);
  TrackerOptions o;
  o.frame_flush_s = 0.03;
  TrackerSource again(path, o);
  fifo.publish(frame_at(0.3, 2));
  EXPECT_EQ(fifo.readers(), 1);
  TrackerFrame r;
  ASSERT_EQ(again.next(r, 10.0), TrackerSource::Status::kFrame);
  EXPECT_NEAR(r.t_s, 0.3, 1e-9);
}

TEST(TrackerFifo, ASlowReaderLosesWholeFramesNeverHalfLines) {
  TempDir d;
  const std::string path = d.path + "/cam";
  TrackerFifo fifo(path);
  TrackerOptions o;
  o.frame_flush_s = 0.03;
  TrackerSource src(path, o);
  // 97 robots are about 3 kB a frame: 200 frames overflow the 64 kB pipe.
  for (int k = 0; k < 200; ++k) fifo.publish(frame_at(0.1 * k, 97));
  EXPECT_GT(fifo.frames_dropped(), 100);
  long frames = 0;
  TrackerFrame r;
  for (int guard = 0; guard < 1000; ++guard) {
    const bool all_written = fifo.flush(0);
    const auto st = src.next(r, 0.1);
    if (st == TrackerSource::Status::kFrame) {
      ++frames;
      EXPECT_EQ(r.robots.size(), 97u) << r.t_s;
    } else if (all_written) {
      break;
    }
  }
  EXPECT_GT(frames, 10);
  EXPECT_EQ(frames + fifo.frames_dropped(), 200);
  EXPECT_EQ(src.stats().malformed, 0);
}

}  // namespace
}  // namespace gs::hardware
