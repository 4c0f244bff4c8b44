// SPDX-License-Identifier: MIT
// TrackerFifo: publishes tracker frames as lines into a named pipe (FIFO).
//
// Why it exists: a vision program often hands its output to the next program through a FIFO, and
// TrackerSource reads one; the virtual rig (`globalswarm virtual-rig --tracker-fifo PATH`) offers
// that path too, so that the FIFO route of `validate --tracker PATH` is tested end to end. The
// write end is opened non-blocking only once a reader has the FIFO open (before that, open()
// fails with ENXIO and readers() is 0). Frames are written whole: the rest of a frame that did
// not fit in the pipe goes first next time and the frames in between are dropped (counted), as
// with a camera that a slow reader cannot keep up with. A reader that closes its end is noticed
// (EPIPE, without a SIGPIPE reaching the process) and a later reader is accepted again.
#pragma once

#include <string>

#include "hardware/tracker_server.h"

namespace gs::hardware {

class TrackerFifo : public TrackerPublisher {
 public:
  /// Makes a FIFO at `path` (mode 0600), or uses the FIFO already there; throws gs::Error when
  /// something else is there or it cannot be made.
  explicit TrackerFifo(std::string path);
  /// Closes the write end (the reader sees the end of the stream) and removes the FIFO if this
  /// object made it.
  ~TrackerFifo() override;
  TrackerFifo(const TrackerFifo&) = delete;
  TrackerFifo& operator=(const TrackerFifo&) = delete;

  std::string spec() const override { return path_; }
  void publish(const TrackerFrame& frame) override;
  int readers() const override { return fd_ >= 0 ? 1 : 0; }
  void poll_accept() override;
  long frames_dropped() const override { return dropped_; }
  /// Writes the rest of a frame that did not fit, waiting at most `timeout_s` for room. True
  /// when nothing is left (also when there is no reader). The destructor does this for 0.2 s,
  /// so a reader never sees a half line at the end of the stream.
  bool flush(double timeout_s);

 private:
  bool send_pending();  // false when the reader is gone
  void drop_reader();
  std::string path_;
  bool created_ = false;
  int fd_ = -1;
  std::string pending_;
  long dropped_ = 0;
};

}  // namespace gs::hardware
