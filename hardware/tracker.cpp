// SPDX-License-Identifier: MIT
#include "hardware/tracker.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstring>
#include <thread>

#include "core/csv.h"
#include "core/error.h"

namespace gs::hardware {
namespace {

double steady_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Connects to tcp://HOST:PORT, HOST being 127.0.0.1 or localhost only.
int connect_localhost(const std::string& spec, double timeout_s) {
  const std::string rest = spec.substr(6);
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) throw gs::Error("tracker '" + spec + "': expected tcp://127.0.0.1:PORT");
  const std::string host = rest.substr(0, colon);
  std::int64_t port = 0;
  if (!gs::parse_int(rest.substr(colon + 1), port) || port < 1 || port > 65535)
    throw gs::Error("tracker '" + spec + "': port must be 1..65535");
  if (host != "127.0.0.1" && host != "localhost")
    throw gs::Error("tracker '" + spec + "': only 127.0.0.1 (localhost) is allowed");
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw gs::Error("tracker '" + spec + "': socket: " + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int r = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  if (r != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    r = ::poll(&p, 1, int(timeout_s * 1000));
    if (r == 0) {
      ::close(fd);
      throw gs::Error("tracker '" + spec + "': no connection within " + std::to_string(timeout_s).substr(0, 4) + " s");
    }
    int err = 0;
    socklen_t len = sizeof err;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
    errno = err;
    r = err == 0 ? 0 : -1;
  }
  if (r != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw gs::Error("tracker '" + spec + "': cannot connect: " + why);
  }
  return fd;
}

}  // namespace

TrackerSource::TrackerSource(const std::string& spec, TrackerOptions options)
    : spec_(spec), opt_(std::move(options)), t0_wall_(steady_s()) {
  if (opt_.max_line_bytes < 16) opt_.max_line_bytes = 16;
  if (spec.rfind("tcp://", 0) == 0) {
    fd_ = connect_localhost(spec, opt_.connect_timeout_s);
    return;
  }
  struct stat st {};
  if (::stat(spec.c_str(), &st) != 0) throw gs::Error("tracker '" + spec + "': " + std::strerror(errno));
  is_fifo_ = S_ISFIFO(st.st_mode);
  if (!is_fifo_ && !S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode))
    throw gs::Error("tracker '" + spec + "': not a file, FIFO or tcp://127.0.0.1:PORT");
  // Non-blocking, so that opening a FIFO does not wait for its writer.
  fd_ = ::open(spec.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw gs::Error("tracker '" + spec + "': " + std::strerror(errno));
}

TrackerSource::~TrackerSource() {
  if (fd_ >= 0) ::close(fd_);
}

double TrackerSource::now() const { return opt_.clock_s ? opt_.clock_s() : steady_s() - t0_wall_; }

bool TrackerSource::parse_line(std::string_view line, Parsed& out) { return parse_line(line, out, nullptr); }

bool TrackerSource::parse_line(std::string_view line, Parsed& out, std::string* why) {
  out = Parsed{};
  auto no = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  auto cut = [](std::string_view v) { return std::string(v.substr(0, 40)) + (v.size() > 40 ? "..." : ""); };
  auto number = [&](std::string_view v, const char* field, double& x) {
    return gs::parse_double(v, x) ||
           no(std::string("field '") + field + "': expected a finite number, found '" + cut(v) + "'");
  };
  std::string_view f[6];
  int n = 0;
  std::size_t pos = 0;
  for (;;) {
    const auto comma = line.find(',', pos);
    if (n == 6) return no("more than 5 fields (expected t_s,id,x_m,y_m or t_s,NAME,x_m,y_m,theta_rad)");
    f[n++] = trim(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (n >= 1 && f[0] == "t_s") {
    out.is_header = true;
    return true;
  }
  if (n != 4 && n != 5)
    return no(std::to_string(n) + " field" + (n == 1 ? "" : "s") +
              " (expected t_s,id,x_m,y_m or t_s,NAME,x_m,y_m,theta_rad)");
  if (!number(f[0], "t_s", out.t_s)) return false;
  std::int64_t id = 0;
  if (gs::parse_int(f[1], id)) {
    if (n != 4) return no("field 'id': a robot line has 4 fields, found 5 (an object's name is not a number)");
    out.robot.id = id;
    return number(f[2], "x_m", out.robot.x_m) && number(f[3], "y_m", out.robot.y_m);
  }
  if (n != 5) return no("field 'id': expected an integer robot id, found '" + cut(f[1]) + "'");
  if (f[1].empty()) return no("field 'name': empty object name");
  for (char c : f[1])
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return no("field 'name': '" + cut(f[1]) + "' is not a name (letters, digits, _ - .)");
  double dummy;
  if (gs::parse_double(f[1], dummy)) return no("field 'name': '" + cut(f[1]) + "' is a number, not a name");
  out.is_object = true;
  out.object.name = std::string(f[1]);
  return number(f[2], "x_m", out.object.x_m) && number(f[3], "y_m", out.object.y_m) &&
         number(f[4], "theta_rad", out.object.theta_rad);
}

void TrackerSource::complete_current() {
  if (!have_current_) return;
  if (have_emitted_ && opt_.expected_period_s > 0) {
    const double dt = current_.t_s - last_emitted_t_;
    if (dt > 1.5 * opt_.expected_period_s) {
      // Saturating: a clock that jumps by 1e300 s must not overflow the counter (fuzz finding).
      const double missing = std::round(dt / opt_.expected_period_s) - 1;
      const long room = std::numeric_limits<long>::max() - stats_.gaps;
      stats_.gaps += missing >= double(room) ? room : long(missing);
    }
  }
  current_.received_s = now();
  last_emitted_t_ = current_.t_s;
  have_emitted_ = true;
  ready_.push_back(std::move(current_));
  current_ = TrackerFrame{};
  have_current_ = false;
}

void TrackerSource::handle_line(std::string_view raw) {
  ++line_no_;
  ++stats_.lines;
  std::string_view line = trim(raw);
  if (line.empty() || line.front() == '#') return;
  std::string why;
  auto bad = [&] {
    ++stats_.malformed;
    if (!stats_.first_bad_line) {
      stats_.first_bad_line = line_no_;
      stats_.first_bad_reason = gs::input_location(spec_, line_no_, "") + " " + why;
    }
  };
  for (char c : line)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || static_cast<unsigned char>(c) >= 0x7f) {
      why = c == '\0' ? "binary data (NUL byte)" : "binary data (a control or non-ASCII byte)";
      return bad();
    }
  Parsed p;
  if (!parse_line(line, p, &why)) return bad();
  if (p.is_header) return;
  if (have_emitted_ && p.t_s <= last_emitted_t_) {
    ++stats_.late;
    return;
  }
  if (have_current_ && p.t_s < current_.t_s) {
    ++stats_.late;
    return;
  }
  if (have_current_ && p.t_s > current_.t_s) complete_current();
  if (!have_current_) {
    current_.t_s = p.t_s;
    have_current_ = true;
  }
  if (p.is_object) {
    auto it = std::find_if(current_.objects.begin(), current_.objects.end(),
                           [&](const TrackedObject& o) { return o.name == p.object.name; });
    if (it != current_.objects.end()) {
      ++stats_.duplicates;
      *it = p.object;
    } else {
      current_.objects.push_back(p.object);
    }
  } else {
    auto it = std::find_if(current_.robots.begin(), current_.robots.end(),
                           [&](const TrackedRobot& r) { return r.id == p.robot.id; });
    if (it != current_.robots.end()) {
      ++stats_.duplicates;
      *it = p.robot;
    } else {
      current_.robots.push_back(p.robot);
    }
  }
}

bool TrackerSource::read_some(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR;
  if (r == 0) return true;
  char tmp[4096];
  ssize_t n = ::read(fd_, tmp, sizeof tmp);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return true;
    return false;
  }
  if (n == 0) {
    // A FIFO without a writer yet reads as end of input: wait for the writer to come.
    if (is_fifo_ && !seen_data_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 5)));
      return true;
    }
    return false;
  }
  seen_data_ = true;
  last_line_wall_ = steady_s();
  for (ssize_t i = 0; i < n; ++i) {
    const char c = tmp[i];
    if (c == '\n') {
      if (skipping_long_) {
        skipping_long_ = false;
        ++line_no_;
        ++stats_.lines;
        ++stats_.too_long;
        ++stats_.malformed;
        if (!stats_.first_bad_line) {
          stats_.first_bad_line = line_no_;
          stats_.first_bad_reason = gs::input_location(spec_, line_no_, "") + " line longer than " +
                                    std::to_string(opt_.max_line_bytes) + " bytes (skipped)";
        }
      } else {
        handle_line(buf_);
      }
      buf_.clear();
    } else if (!skipping_long_) {
      buf_.push_back(c);
      if (buf_.size() > opt_.max_line_bytes) {
        skipping_long_ = true;
        buf_.clear();
      }
    }
  }
  return true;
}

TrackerSource::Status TrackerSource::next(TrackerFrame& out, double timeout_s) {
  const double deadline = steady_s() + std::max(0.0, timeout_s);
  for (;;) {
    if (!ready_.empty()) {
      out = std::move(ready_.front());
      ready_.erase(ready_.begin());
      ++stats_.frames;
      return Status::kFrame;
    }
    if (eof_) {
      if (!buf_.empty() && !skipping_long_) {  // a last line without LF
        handle_line(buf_);
        buf_.clear();
      }
      if (skipping_long_) {  // a last over-long line without LF is counted too
        skipping_long_ = false;
        ++line_no_;
        ++stats_.lines;
        ++stats_.too_long;
        ++stats_.malformed;
        if (!stats_.first_bad_line) {
          stats_.first_bad_line = line_no_;
          stats_.first_bad_reason = gs::input_location(spec_, line_no_, "") + " line longer than " +
                                    std::to_string(opt_.max_line_bytes) + " bytes (skipped)";
        }
      }
      if (have_current_) {
        complete_current();
        continue;
      }
      return Status::kEnd;
    }
    const double t = steady_s();
    if (have_current_ && t - last_line_wall_ >= opt_.frame_flush_s) {
      // Silence is judged on the stream, not on the caller: lines that arrived while the caller
      // was busy (or descheduled) are read first, so a frame is not cut in two.
      const double before = last_line_wall_;
      if (!read_some(0)) {
        eof_ = true;
        continue;
      }
      if (last_line_wall_ != before) continue;
      complete_current();
      continue;
    }
    if (t >= deadline) return Status::kTimeout;
    double wait = deadline - t;
    if (have_current_) wait = std::min(wait, last_line_wall_ + opt_.frame_flush_s - t);
    if (!read_some(std::max(0, int(std::ceil(wait * 1000))))) eof_ = true;
  }
}

}  // namespace gs::hardware
