// SPDX-License-Identifier: MIT
// The sweep journal, DIR/journal.log: one complete, checksummed line per finished run.
//
// Why it exists: a sweep of thousands of runs must survive being killed. runs.csv is rebuilt
// from the journal (sorted by run index, written atomically), so it is never half-written, and
// --resume reads the journal to skip the runs already done.
//
// Format: a header line "# globalswarm sweep journal v1 fingerprint=<16 hex> runs=<N>", then per
// run "<runs.csv row>\t<wall_s>\t<worker>\t<FNV-1a 64 of the text before this tab, 16 hex>\n".
// Each line goes out in one write(2) on an O_APPEND descriptor as soon as its run ends, so a
// SIGKILL can at worst leave one partial line at the end, which the checksum and the missing
// newline reject. fdatasync runs on a background thread every sync_interval_s when lines were
// added (and at close), so the coordinator never waits for the disk (about 5 ms per fdatasync
// here, more under load); a power loss can drop the runs of that last interval, which --resume
// then simply redoes.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace gs::sweep {

/// The text a worker sends back for one run: "<runs.csv row>\t<wall_s>\t<worker>".
std::string journal_payload(const std::string& row, double wall_s, const std::string& worker);
/// payload + "\t" + checksum + "\n".
std::string journal_line(const std::string& payload);
/// The run index at the start of a row or payload; throws gs::Error if there is none.
std::size_t payload_index(const std::string& payload);

struct JournalContents {
  std::string fingerprint;
  std::size_t runs = 0;
  std::map<std::size_t, std::string> rows;  ///< run index -> runs.csv row (first valid line wins)
  std::size_t rejected = 0;                 ///< lines with a bad checksum or no newline
  std::size_t valid_bytes = 0;              ///< offset just past the last complete line
};

/// Parses a journal's text. Throws gs::Error naming `path` if the header is missing or bad.
JournalContents parse_journal(const std::string& text, const std::string& path);

class Journal {
 public:
  /// Creates a new journal (fails if `path` exists) or, with `resume`, opens an existing one
  /// for appending after cutting a partial last line.
  Journal(const std::string& path, const std::string& header_line, bool resume, std::size_t valid_bytes,
          double sync_interval_s = 0.5);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Appends one line (one write(2)); the background thread syncs it within the interval.
  void append(const std::string& payload);
  /// fdatasync now, on the calling thread. Throws gs::Error on failure.
  void sync();
  const std::string& path() const { return path_; }

 private:
  void syncer();
  std::string path_;
  int fd_ = -1;
  std::atomic<bool> dirty_{false};
  std::chrono::duration<double> interval_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

std::string journal_header(const std::string& fingerprint, std::size_t runs);

}  // namespace gs::sweep
