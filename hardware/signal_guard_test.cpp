// SPDX-License-Identifier: MIT
#include "hardware/signal_guard.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>

namespace gs::hardware {
namespace {

TEST(SignalGuard, TurnsSigtermIntoAStopRequest) {
  SignalGuard guard;
  EXPECT_FALSE(guard.stop_requested());
  EXPECT_FALSE(guard.wait_for(std::chrono::milliseconds(30)));
  ::kill(::getpid(), SIGTERM);                            // would kill the test without the guard
  EXPECT_TRUE(guard.wait_for(std::chrono::seconds(10)));  // nominally at once
  EXPECT_EQ(guard.signal_number(), SIGTERM);
}

TEST(SignalGuard, TurnsSigintIntoAStopRequest) {
  SignalGuard guard;
  ::kill(::getpid(), SIGINT);
  EXPECT_TRUE(guard.wait_for(std::chrono::seconds(10)));  // nominally at once
  EXPECT_EQ(guard.signal_number(), SIGINT);
}

}  // namespace
}  // namespace gs::hardware
