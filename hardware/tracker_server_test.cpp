// SPDX-License-Identifier: MIT
#include "hardware/tracker_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "hardware/tracker.h"

namespace gs::hardware {
namespace {

TEST(TrackerServer, FormatsLinesThatTheSourceParses) {
  TrackerFrame f;
  f.t_s = 12.25;
  f.robots = {{7, 0.123456, -0.5}, {8, -0.75, 0.6}};
  f.objects = {{"door", 0.0, -0.6, 0.3927}};
  const std::string text = format_tracker_frame(f);
  EXPECT_EQ(text,
            "12.250000,7,0.12346,-0.50000\n"
            "12.250000,8,-0.75000,0.60000\n"
            "12.250000,door,0.00000,-0.60000,0.39270\n");
  TrackerSource::Parsed p;
  ASSERT_TRUE(TrackerSource::parse_line("12.250000,door,0.00000,-0.60000,0.39270", p));
  EXPECT_TRUE(p.is_object);
  EXPECT_DOUBLE_EQ(p.object.theta_rad, 0.3927);
}

TEST(TrackerServer, PublishesFramesToATrackerSourceOverLoopback) {
  TrackerServer server;  // a free port on 127.0.0.1
  ASSERT_GT(server.port(), 0);
  TrackerOptions o;
  o.frame_flush_s = 0.03;
  TrackerSource src(server.spec(), o);
  // The connection is accepted at the next publish.
  std::vector<TrackerFrame> got;
  for (int k = 0; k < 5; ++k) {
    TrackerFrame f;
    f.t_s = 0.5 * k;
    for (int id = 1; id <= 3; ++id) f.robots.push_back({id, 0.1 * id + 0.01 * k, -0.2 * id});
    f.objects.push_back({"object", 0.02 * k, 0.0, 0.1 * k});
    server.publish(f);
    EXPECT_EQ(server.readers(), 1);
    TrackerFrame r;
    ASSERT_EQ(src.next(r, 10.0), TrackerSource::Status::kFrame) << k;
    got.push_back(r);
  }
  ASSERT_EQ(got.size(), 5u);
  EXPECT_DOUBLE_EQ(got[4].t_s, 2.0);
  ASSERT_EQ(got[4].robots.size(), 3u);
  EXPECT_NEAR(got[4].robots[2].x_m, 0.34, 1e-9);
  EXPECT_NEAR(got[4].robots[2].y_m, -0.6, 1e-9);
  EXPECT_NEAR(got[3].objects.at(0).theta_rad, 0.3, 1e-9);
  EXPECT_EQ(src.stats().malformed, 0);
  EXPECT_EQ(server.frames_dropped(), 0);
}

TEST(TrackerServer, AReaderThatHangsUpIsDropped) {
  TrackerServer server;
  {
    TrackerSource src(server.spec());
    server.poll_accept();
    EXPECT_EQ(server.readers(), 1);
  }
  TrackerFrame f;
  f.robots = {{1, 0, 0}};
  // The first send after the hang-up may still succeed (the kernel learns of the RST from it).
  for (int i = 0; i < 2000 && server.readers() > 0; ++i) {  // at most about 10 s
    server.publish(f);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(server.readers(), 0);
}

}  // namespace
}  // namespace gs::hardware
