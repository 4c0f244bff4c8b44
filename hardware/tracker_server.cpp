// SPDX-License-Identifier: MIT
#include "hardware/tracker_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/core.h>

#include "core/error.h"

namespace gs::hardware {

std::string format_tracker_frame(const TrackerFrame& f) {
  std::string out;
  for (const auto& r : f.robots) out += fmt::format("{:.6f},{},{:.5f},{:.5f}\n", f.t_s, r.id, r.x_m, r.y_m);
  for (const auto& o : f.objects)
    out += fmt::format("{:.6f},{},{:.5f},{:.5f},{:.5f}\n", f.t_s, o.name, o.x_m, o.y_m, o.theta_rad);
  return out;
}

TrackerServer::TrackerServer(int port) {
  if (port < 0 || port > 65535) throw gs::Error("tracker server: port must be 0..65535");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw gs::Error(std::string("tracker server: socket: ") + std::strerror(errno));
  int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // this machine only
  a.sin_port = htons(std::uint16_t(port));
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 4) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw gs::Error("tracker server: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

TrackerServer::~TrackerServer() {
  for (auto& c : clients_) ::close(c.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

std::string TrackerServer::spec() const { return "tcp://127.0.0.1:" + std::to_string(port_); }

void TrackerServer::poll_accept() {
  for (;;) {
    int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    clients_.push_back(Client{fd, {}});
  }
}

namespace {
// Sends as much of `data` as the socket takes now; returns false when the reader is gone.
bool send_some(int fd, std::string& data) {
  while (!data.empty()) {
    ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      data.erase(0, std::size_t(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return true;
    } else {
      return false;
    }
  }
  return true;
}
}  // namespace

void TrackerServer::publish(const TrackerFrame& frame) {
  poll_accept();
  const std::string text = format_tracker_frame(frame);
  for (std::size_t i = 0; i < clients_.size();) {
    Client& c = clients_[i];
    bool alive = send_some(c.fd, c.pending);  // the rest of an earlier frame first: no half lines
    if (alive && c.pending.empty()) {
      c.pending = text;
      alive = send_some(c.fd, c.pending);
    } else if (alive) {
      ++dropped_;  // still busy with the last frame: this one is lost for this reader
    }
    if (!alive) {
      ::close(c.fd);
      clients_.erase(clients_.begin() + long(i));
      continue;
    }
    ++i;
  }
}

}  // namespace gs::hardware
