// SPDX-License-Identifier: MIT
#include "core/sweep/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "core/sweep/sweep_def.h"

namespace gs::sweep {

std::string journal_payload(const std::string& row, double wall_s, const std::string& worker) {
  return fmt::format("{}\t{}\t{}", row, wall_s, worker);
}

std::string journal_line(const std::string& payload) { return fmt::format("{}\t{:016x}\n", payload, fnv1a64(payload)); }

std::size_t payload_index(const std::string& p) {
  std::size_t i = 0, v = 0;
  while (i < p.size() && p[i] >= '0' && p[i] <= '9') v = v * 10 + std::size_t(p[i++] - '0');
  if (i == 0 || i > 18 || (i < p.size() && p[i] != ',' && p[i] != '\t'))
    throw Error(fmt::format("sweep: malformed result row '{}'", p.substr(0, 60)));
  return v;
}

std::string journal_header(const std::string& fp, std::size_t runs) {
  return fmt::format("# globalswarm sweep journal v1 fingerprint={} runs={}\n", fp, runs);
}

JournalContents parse_journal(const std::string& text, const std::string& path) {
  JournalContents j;
  const std::string magic = "# globalswarm sweep journal v1 fingerprint=";
  std::size_t eol = text.find('\n');
  if (text.compare(0, magic.size(), magic) != 0 || eol == std::string::npos)
    throw Error(fmt::format("{}:1: not a globalswarm sweep journal", path));
  const std::string head = text.substr(magic.size(), eol - magic.size());
  const auto sp = head.find(" runs=");
  if (sp == std::string::npos) throw Error(fmt::format("{}:1: journal header has no run count", path));
  j.fingerprint = head.substr(0, sp);
  j.runs = std::stoull(head.substr(sp + 6));
  std::size_t pos = eol + 1;
  j.valid_bytes = pos;
  while (pos < text.size()) {
    std::size_t e = text.find('\n', pos);
    if (e == std::string::npos) {  // a partial last line: the process died writing it
      ++j.rejected;
      break;
    }
    const std::string line = text.substr(pos, e - pos);
    pos = e + 1;
    j.valid_bytes = pos;
    const auto tab = line.rfind('\t');
    if (tab == std::string::npos || line.size() - tab - 1 != 16 ||
        fmt::format("{:016x}", fnv1a64(std::string_view(line).substr(0, tab))) != line.substr(tab + 1)) {
      ++j.rejected;
      continue;
    }
    const std::string payload = line.substr(0, tab);
    const auto t2 = payload.rfind('\t');
    const auto t1 = t2 == std::string::npos ? std::string::npos : payload.rfind('\t', t2 - 1);
    if (t1 == std::string::npos) {
      ++j.rejected;
      continue;
    }
    std::string row = payload.substr(0, t1);
    std::size_t index;
    try {
      index = payload_index(row);
    } catch (const Error&) {
      ++j.rejected;
      continue;
    }
    if (index < j.runs) j.rows.emplace(index, std::move(row));
    else ++j.rejected;
  }
  return j;
}

Journal::Journal(const std::string& path, const std::string& header, bool resume, std::size_t valid_bytes,
                 double sync_interval_s)
    : path_(path), interval_(sync_interval_s) {
  fd_ = ::open(path.c_str(), resume ? (O_WRONLY | O_APPEND) : (O_WRONLY | O_APPEND | O_CREAT | O_EXCL), 0644);
  if (fd_ < 0) throw Error(fmt::format("{}: cannot open the sweep journal: {}", path, std::strerror(errno)));
  if (resume) {
    if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0)
      throw Error(fmt::format("{}: cannot cut the partial last line: {}", path, std::strerror(errno)));
  } else if (::write(fd_, header.data(), header.size()) != static_cast<ssize_t>(header.size())) {
    throw Error(fmt::format("{}: write failed: {}", path, std::strerror(errno)));
  }
  ::fdatasync(fd_);
  thread_ = std::thread([this] { syncer(); });
}

Journal::~Journal() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) {
    if (dirty_) ::fdatasync(fd_);
    ::close(fd_);
  }
}

void Journal::syncer() {
  std::unique_lock<std::mutex> l(m_);
  while (!stop_) {
    cv_.wait_for(l, interval_, [this] { return stop_; });
    if (dirty_.exchange(false)) {
      l.unlock();
      ::fdatasync(fd_);  // a failure here shows again in the final sync()
      l.lock();
    }
  }
}

void Journal::append(const std::string& payload) {
  const std::string line = journal_line(payload);
  std::size_t off = 0;
  while (off < line.size()) {  // one write(2) in practice; loop only on a short write
    ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
    off += std::size_t(n);
  }
  dirty_ = true;
}

void Journal::sync() {
  dirty_ = false;
  if (::fdatasync(fd_) != 0) throw Error(fmt::format("{}: fdatasync failed: {}", path_, std::strerror(errno)));
}

}  // namespace gs::sweep
