// SPDX-License-Identifier: MIT
// The bad-input catalogue for the firmware's reply lines as the host reads them. A
// board on a pseudo-terminal answers the host's commands with malformed lines; LightRig must
// never accept them as acknowledgements, must not hang or grow without bound, and when it gives
// up its message names the port, the reply (the field, for a STATE mask) and the reason.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "hardware/light_rig.h"

namespace gs::hardware {
namespace {

// A board that answers each command line through `respond` (which returns the raw bytes to send).
class FakeBoard {
 public:
  using Respond = std::function<std::string(const std::string& line)>;
  explicit FakeBoard(Respond respond) : respond_(std::move(respond)) {
    char name[128] = {};
    if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw gs::Error("openpty failed");
    termios t{};
    ::tcgetattr(slave_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
    path_ = name;
    // Non-blocking: a reply the host no longer reads (it gave up, or closed) must not block the
    // board's thread, or its destructor would wait for ever.
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    thread_ = std::thread([this] { loop(); });
  }
  ~FakeBoard() {
    stop_ = true;
    thread_.join();
    ::close(master_);
    ::close(slave_);
  }
  const std::string& path() const { return path_; }

 private:
  void loop() {
    std::string buf;
    while (!stop_) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 10) <= 0) continue;
      char tmp[256];
      const ssize_t n = ::read(master_, tmp, sizeof tmp);
      if (n <= 0) continue;
      buf.append(tmp, std::size_t(n));
      for (auto nl = buf.find('\n'); nl != std::string::npos; nl = buf.find('\n')) {
        std::string line = buf.substr(0, nl);
        buf.erase(0, nl + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string out = respond_(line);
        for (std::size_t done = 0; done < out.size() && !stop_;) {
          const ssize_t w = ::write(master_, out.data() + done, out.size() - done);
          if (w > 0) done += std::size_t(w);
          else std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      }
    }
  }
  Respond respond_;
  int master_ = -1, slave_ = -1;
  std::string path_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

LightRigOptions fast() {
  LightRigOptions o;
  o.ready_wait_s = 0.05;
  o.ack_timeout_s = 0.25;  // generous: the machine may be loaded
  o.retries = 1;
  o.keepalive_period_s = 0;
  o.reconnect_timeout_s = 0.3;
  o.reconnect_interval_s = 0.05;
  o.lights_off_on_close = false;
  return o;
}

// Field i (0-based) of a space-separated command line.
std::string field(const std::string& line, int i) {
  std::size_t a = 0;
  for (int k = 0; k < i; ++k) {
    a = line.find(' ', a);
    if (a == std::string::npos) return "";
    ++a;
  }
  return line.substr(a, line.find(' ', a) - a);
}

// Answers pings correctly; `q` answers Q, `l` answers "L mask seq".
FakeBoard::Respond board(std::function<std::string(const std::string&)> q,
                         std::function<std::string(const std::string&, const std::string&)> l) {
  return [q, l](const std::string& line) -> std::string {
    if (line.rfind("P ", 0) == 0) return "PONG " + field(line, 1) + "\n";
    if (line == "Q") return q ? q(line) : "";
    if (line.rfind("L ", 0) == 0) return l ? l(field(line, 1), field(line, 2)) : "";
    return "";
  };
}

enum class Action { open, query, set_mask };

struct Case {
  const char* name;
  FakeBoard::Respond respond;
  Action action;
  std::vector<std::string> expected;  // "@" at the start stands for the port's path
};

std::string ok_line(const std::string& m, const std::string& s) { return "OK " + m + " " + s + "\n"; }

TEST(LightRigBadInput, Catalogue) {
  const std::string huge(4 << 20, 'P');  // a 4 MiB line, far over the 256-byte limit
  const std::vector<Case> cases = {
      // truncated replies
      {"pong_without_seq",
       [](const std::string&) { return std::string("PONG\n"); },
       Action::open,
       {"serial port '@'", "does not answer", "no PONG to 2 pings", "the last line it sent: 'PONG'"}},
      {"state_cut",
       board([](const std::string&) { return std::string("STATE \n"); }, nullptr),
       Action::query,
       {"light rig on '@'", "bad reply 'STATE '", "field 'mask'", "is not 0..255"}},
      {"ok_without_seq",
       board(nullptr, [](const std::string& m, const std::string&) { return "OK " + m + "\n"; }),
       Action::set_mask,
       {"light rig on '@'", "does not acknowledge light commands", "the last line it sent: 'OK 5'"}},
      // wrong types
      {"state_word",
       board([](const std::string&) { return std::string("STATE north\n"); }, nullptr),
       Action::query,
       {"light rig on '@'", "bad reply 'STATE north'", "field 'mask'"}},
      {"ok_word_seq",
       board(nullptr, [](const std::string& m, const std::string&) { return "OK " + m + " seven\n"; }),
       Action::set_mask,
       {"light rig on '@'", "does not acknowledge", "'OK 5 seven'"}},
      // NaN and infinity, negative and out-of-range masks
      {"state_nan",
       board([](const std::string&) { return std::string("STATE nan\n"); }, nullptr),
       Action::query,
       {"light rig on '@'", "bad reply 'STATE nan'", "field 'mask'"}},
      {"state_inf",
       board([](const std::string&) { return std::string("STATE inf\n"); }, nullptr),
       Action::query,
       {"bad reply 'STATE inf'", "field 'mask'"}},
      {"state_negative",
       board([](const std::string&) { return std::string("STATE -1\n"); }, nullptr),
       Action::query,
       {"bad reply 'STATE -1'", "field 'mask'", "is not 0..255"}},
      {"state_256",
       board([](const std::string&) { return std::string("STATE 256\n"); }, nullptr),
       Action::query,
       {"bad reply 'STATE 256'", "field 'mask'", "is not 0..255"}},
      {"state_1e7",
       board([](const std::string&) { return std::string("STATE 10000000\n"); }, nullptr),
       Action::query,
       {"bad reply 'STATE 10000000'", "field 'mask'"}},
      {"ok_other_mask",
       board(nullptr, [](const std::string&, const std::string& s) { return ok_line("6", s); }),
       Action::set_mask,
       {"light rig on '@'", "does not acknowledge", "'OK 6 "}},
      // duplicate and late (earlier-sequence) acknowledgements are ignored, not trusted
      {"only_old_seq",
       board(nullptr,
             [](const std::string& m, const std::string& s) { return ok_line(m, std::to_string(std::stoul(s) - 1)); }),
       Action::set_mask,
       {"light rig on '@'", "does not acknowledge"}},
      // binary garbage, NUL bytes, a line over the limit, and silence (the empty file of a port)
      {"garbage_to_ping",
       [](const std::string&) { return std::string("\x01\x02\xff\xfe garbage\n"); },
       Action::open,
       {"serial port '@'", "does not answer", "'\\x01\\x02\\xff\\xfe garbage'"}},
      {"nul_in_pong",
       [](const std::string& l) { return std::string("PONG\0 ", 6) + field(l, 1) + "\n"; },
       Action::open,
       {"serial port '@'", "does not answer", "'PONG\\x00 "}},
      {"nul_in_state",
       board([](const std::string&) { return std::string("STATE 5\0\n", 9); }, nullptr),
       Action::query,
       {"bad reply 'STATE 5\\x00'", "field 'mask'"}},
      {"huge_line",
       [huge](const std::string&) { return huge + "\n"; },
       Action::open,
       {"serial port '@'", "does not answer"}},
      {"silence",
       [](const std::string&) { return std::string(); },
       Action::open,
       {"serial port '@'", "does not answer (no READY within 0.05 s, no PONG to 2 pings)"}},
  };
  for (const auto& c : cases) {
    FakeBoard b(c.respond);
    std::string what;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      LightRig rig(b.path(), fast());
      if (c.action == Action::query) (void)rig.query();
      if (c.action == Action::set_mask) rig.set_mask(5);
    } catch (const gs::Error& e) {
      what = e.what();
    }
    // Nominally under 1 s (a READY wait of 0.05 s, two attempts of 0.25 s, a 0.3 s reconnect):
    // the bound only catches a hang.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0) << c.name;
    ASSERT_FALSE(what.empty()) << c.name << ": accepted";
    for (std::string f : c.expected) {
      for (auto at = f.find('@'); at != std::string::npos; at = f.find('@')) f.replace(at, 1, b.path());
      EXPECT_NE(what.find(f), std::string::npos) << c.name << ": '" << f << "' not in: " << what;
    }
  }
}

// A late duplicate of an earlier acknowledgement arrives before the right one: it is counted
// as unsolicited and the command still succeeds on its own acknowledgement.
TEST(LightRigBadInput, LateAndDuplicateAcksAreNotTrusted) {
  FakeBoard b(board([](const std::string&) { return std::string("STATE 5\n"); },
                    [](const std::string& m, const std::string& s) {
                      return ok_line(m, std::to_string(std::stoul(s) - 1)) + ok_line(m, s) + ok_line(m, s);
                    }));
  LightRig rig(b.path(), fast());
  rig.set_mask(5);
  EXPECT_EQ(rig.query(), 5);  // the duplicate OK is read (and ignored) before STATE
  EXPECT_GE(rig.stats().unsolicited, 2);
}

}  // namespace
}  // namespace gs::hardware
