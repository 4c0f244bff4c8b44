// SPDX-License-Identifier: MIT
// TrackerServer: publishes tracker frames as lines on a TCP port of 127.0.0.1.
//
// Why it exists: the virtual rig must look like the overhead vision system to `validate`, which
// reads `tcp://127.0.0.1:PORT` through TrackerSource. This is the other end: it listens on the
// loopback interface only, accepts any number of readers without blocking, and writes each
// frame to each of them as the lines TrackerSource parses. A reader that cannot keep up loses
// whole frames (never half lines), as with a real camera; a reader that hangs up is dropped.
#pragma once

#include <string>
#include <vector>

#include "hardware/tracker.h"

namespace gs::hardware {

/// The lines of one frame, each ending in LF: robots "t_s,id,x_m,y_m", objects
/// "t_s,NAME,x_m,y_m,theta_rad"; 6 decimals for time, 5 for metres and radians.
std::string format_tracker_frame(const TrackerFrame& frame);

/// Where the virtual rig's camera writes: a TCP port (TrackerServer) or a FIFO (TrackerFifo,
/// tracker_fifo.h). Both never block, send whole frames and drop frames a slow reader cannot take.
class TrackerPublisher {
 public:
  virtual ~TrackerPublisher() = default;
  /// What to give TrackerSource (and to print): "tcp://127.0.0.1:PORT" or the FIFO's path.
  virtual std::string spec() const = 0;
  /// Sends the frame to every reader (accepting new ones first). Never blocks.
  virtual void publish(const TrackerFrame& frame) = 0;
  /// Readers connected after the last publish()/poll_accept().
  virtual int readers() const = 0;
  /// Accepts waiting readers (also done by publish()).
  virtual void poll_accept() = 0;
  virtual long frames_dropped() const = 0;
};

class TrackerServer : public TrackerPublisher {
 public:
  /// Listens on 127.0.0.1:port (0 = a free port). Throws gs::Error.
  explicit TrackerServer(int port = 0);
  ~TrackerServer() override;
  TrackerServer(const TrackerServer&) = delete;
  TrackerServer& operator=(const TrackerServer&) = delete;

  int port() const { return port_; }
  /// "tcp://127.0.0.1:PORT", for TrackerSource and for printing.
  std::string spec() const override;
  void publish(const TrackerFrame& frame) override;
  int readers() const override { return int(clients_.size()); }
  void poll_accept() override;
  long frames_dropped() const override { return dropped_; }

 private:
  struct Client {
    int fd;
    std::string pending;  // the rest of a frame that did not fit in the socket buffer
  };
  int listen_fd_ = -1;
  int port_ = 0;
  std::vector<Client> clients_;
  long dropped_ = 0;
};

}  // namespace gs::hardware
