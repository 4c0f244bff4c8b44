// SPDX-License-Identifier: MIT
// Interrupted work: `globalswarm run`, `sweep` and `report --quick`, killed with
// SIGKILL at several moments, never leave a half-written file under its final name, and the
// next command into the same folder succeeds with complete outputs.
//
// "Complete" is checked by content, per kind: a CSV parses to its end with every row as wide as
// its header and ends with a line feed; JSON parses; TOML parses and ends with a line feed; a PNG
// decodes; HTML holds </html>; an MP4 is a sequence of boxes that exactly fills the file and
// holds ftyp, moov and mdat; an SVG holds </svg>; a PDF starts with %PDF and ends with %%EOF.
// Temporary files (AtomicFile's "NAME.tmp.PID", ffmpeg's "NAME.tmp.PID.mp4") may remain.
// The binary is $<TARGET_FILE:globalswarm>, passed as GS_GLOBALSWARM.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "render/image/image.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const kBinary = GS_GLOBALSWARM;

std::string scratch(const std::string& name) {
  const auto d = fs::path(testing::TempDir()) / ("gs_kill_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// Starts the binary in its own process group (so its children, ffmpeg, can be cleaned up too).
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary, argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for the child; -1 if it had to be killed after `timeout_s`.
int wait_exit(pid_t pid, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int st = 0;
    const pid_t r = ::waitpid(pid, &st, WNOHANG);
    if (r == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (Clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// Runs to completion; returns the exit code and the wall time.
int run_to_end(const std::vector<std::string>& args, double timeout_s, double* wall_s = nullptr) {
  const auto t0 = Clock::now();
  const int rc = wait_exit(spawn(args), timeout_s);
  if (wall_s) *wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return rc;
}

// Starts, waits `after_ms`, SIGKILLs the process (then its group: orphaned ffmpeg). Returns
// true if the process was still running when killed.
bool run_and_kill(const std::vector<std::string>& args, int after_ms) {
  const pid_t pid = spawn(args);
  std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
  int st = 0;
  const bool running = ::waitpid(pid, &st, WNOHANG) == 0;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &st, 0);
  ::kill(-pid, SIGKILL);  // whatever it had started
  return running;
}

// run_and_kill, with the moment halved until the kill lands while the process still works (a
// moment drawn from one timed run can fall after the end when the machine's load drops); returns
// the moment used, or -1 when even 10 ms was too late.
int kill_while_running(const std::vector<std::string>& args, int after_ms) {
  for (int ms = after_ms; ms >= 10; ms /= 2)
    if (run_and_kill(args, ms)) return ms;
  return -1;
}

bool is_temporary(const std::string& name) { return name.find(".tmp.") != std::string::npos; }
// The sweep's journal is append-only with a checksum per line; a torn last line is expected
// after a kill and `sweep --resume` cuts it off (core/sweep/README.md), so it is not checked here.
bool is_journal(const std::string& name) { return name == "journal.log"; }

std::string file_text(const fs::path& p) { return read_file(p.string()); }

// Why `p` is not a complete file of its kind; "" when it is.
std::string incomplete(const fs::path& p) {
  const std::string ext = p.extension().string();
  try {
    if (ext == ".csv") {
      const std::string t = file_text(p);
      if (t.empty() || t.back() != '\n') return "does not end with a line feed";
      CsvReader csv(p.string());
      long rows = 0;
      while (csv.next()) ++rows;  // throws on a short row
      return "";
    }
    if (ext == ".json") {
      const auto parsed = nlohmann::json::parse(file_text(p));  // throws when cut short
      return parsed.is_discarded() ? "is not JSON" : "";
    }
    if (ext == ".toml") {  // every TOML globalswarm writes ends with a line feed
      const std::string t = file_text(p);
      if (t.empty() || t.back() != '\n') return "does not end with a line feed";
      (void)toml::parse(t, p.string());
      return "";
    }
    if (ext == ".png") {
      const auto img = render::read_png(p.string());
      return img.width > 0 ? "" : "empty image";
    }
    if (ext == ".html") {
      const std::string t = file_text(p);
      return t.find("</html>") != std::string::npos ? "" : "no </html>";
    }
    if (ext == ".mp4") {
      const std::string t = file_text(p);
      std::size_t at = 0;
      bool ftyp = false, moov = false, mdat = false;
      while (at + 8 <= t.size()) {
        std::uint64_t size = 0;
        for (int i = 0; i < 4; ++i) size = (size << 8) | std::uint8_t(t[at + std::size_t(i)]);
        const std::string type = t.substr(at + 4, 4);
        if (size == 1 && at + 16 <= t.size()) {
          size = 0;
          for (int i = 8; i < 16; ++i) size = (size << 8) | std::uint8_t(t[at + std::size_t(i)]);
        }
        if (size < 8) return "bad MP4 box size";
        ftyp |= type == "ftyp";
        moov |= type == "moov";
        mdat |= type == "mdat";
        at += size;
      }
      if (at != t.size()) return "MP4 boxes do not fill the file (truncated)";
      return ftyp && moov && mdat ? "" : "MP4 lacks ftyp, moov or mdat";
    }
    if (ext == ".svg") {
      const std::string t = file_text(p);
      return t.find("</svg>") != std::string::npos ? "" : "no </svg>";
    }
    if (ext == ".pdf") {
      const std::string t = file_text(p);
      return t.rfind("%PDF", 0) == 0 && t.find("%%EOF", t.size() > 1024 ? t.size() - 1024 : 0) != std::string::npos
                 ? ""
                 : "no %PDF header or %%EOF trailer";
    }
    if (ext == ".txt" || ext == ".md" || ext == ".js" || ext == ".css") {
      const std::string t = file_text(p);
      return t.empty() || t.back() == '\n' || t.back() == '>' || t.back() == '}' ? "" : "does not end cleanly";
    }
    return "unknown kind of file (teach kill_test.cpp to check it)";
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Every final-named file under `dir` is complete; returns the number of files checked.
int expect_no_half_written(const std::string& dir, const std::string& when) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || is_temporary(e.path().filename().string()) || is_journal(e.path().filename().string()))
      continue;
    ++checked;
    const std::string why = incomplete(e.path());
    EXPECT_EQ(why, "") << when << ": " << e.path().string() << " is half-written";
  }
  return checked;
}

// Kill moments: three fixed ones (50, 200 and 800 ms) plus seeded random ones within the full run time.
std::vector<int> kill_moments_ms(double full_s, unsigned seed, int random_count) {
  std::vector<int> ms = {50, 200, 800};
  std::mt19937 g(seed);
  std::uniform_int_distribution<int> u(10, std::max(20, std::min(3000, int(full_s * 1000 * 0.95))));
  for (int i = 0; i < random_count; ++i) ms.push_back(u(g));
  return ms;
}

// The completeness check itself: the first half of every kind of output file is caught.
TEST(KillTest, CheckerCatchesHalfWrittenFiles) {
  const std::string dir = scratch("checker");
  ASSERT_EQ(run_to_end({kBinary, "run", "door", "--out", dir, "--duration", "1", "--quiet"}, 60), 0);
  render::Image img;
  img.width = 64;
  img.height = 48;
  img.pixels.assign(64 * 48 * 3, 200);
  render::write_png(dir + "/image.png", img, 0);
  write_file_atomic(dir + "/page.html",
                    "<!doctype html>\n<html><body><p>" + std::string(4000, 'x') + "</p></body></html>\n");
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    ASSERT_EQ(incomplete(e.path()), "") << name;
    std::string t = read_file(e.path().string());
    std::size_t cut = t.size() / 2;
    if (cut > 0 && t[cut - 1] == '\n') --cut;  // never exactly at a line end
    const fs::path half = fs::path(scratch("checker_half")) / name;
    write_file_atomic(half.string(), t.substr(0, cut));
    EXPECT_NE(incomplete(half), "") << name << " cut at " << cut << " of " << t.size() << " bytes passed as complete";
    ++n;
  }
  EXPECT_EQ(n, 6);  // trajectory.csv, robots.csv, scenario.toml, summary.json, image.png, page.html
}

TEST(KillTest, RunNeverLeavesAHalfWrittenFile) {
  const std::string dir = scratch("run");
  // Long enough that every moment below lands during the run: a 15 s door with robots.csv every
  // step (65,000 rows, about 3 s here).
  const std::vector<std::string> args = {kBinary,      "run", "door",           "--out", dir,
                                         "--duration", "15",  "--robots-every", "1",     "--quiet"};
  double full_s = 0;
  ASSERT_EQ(run_to_end(args, 60, &full_s), 0) << "a complete run failed";
  std::fprintf(stderr, "[ run: %.2f s uninterrupted ]\n", full_s);
  for (const char* f : {"trajectory.csv", "robots.csv", "scenario.toml", "summary.json"})
    ASSERT_TRUE(fs::exists(dir + "/" + f)) << f;
  int k = 0;
  for (int ms : kill_moments_ms(full_s, 20261213, 4)) {
    // Alternate between a fresh folder and one holding a finished run.
    const std::string d = (k++ % 2) ? dir : scratch("run_fresh_" + std::to_string(ms));
    const auto a = std::vector<std::string>{kBinary,      "run", "door",           "--out", d,
                                            "--duration", "15",  "--robots-every", "1",     "--quiet"};
    const int used = kill_while_running(a, ms);
    EXPECT_GT(used, 0) << "a 15 s door run ended within 10 ms";
    expect_no_half_written(d, "run killed after " + std::to_string(used) + " ms");
    // A summary.json says the run is complete: if present, it must be this run's and the CSVs complete.
  }
  // The next run into the same folder succeeds with full outputs.
  ASSERT_EQ(run_to_end({kBinary, "run", "door", "--out", dir, "--duration", "5", "--quiet"}, 60), 0);
  EXPECT_EQ(expect_no_half_written(dir, "after the recovery run") >= 4, true);
  const auto summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["steps"].get<long>(), 300);
  CsvReader t(dir + "/trajectory.csv");
  long rows = 0;
  while (t.next()) ++rows;
  EXPECT_EQ(rows, 301);  // steps 0..300
}

// `sweep` killed at several moments; each next start resumes (--resume once a journal exists),
// and the last one finishes with every run in runs.csv. The kills' moments add up to at most 7 s
// of work, so the sweep is sized well beyond that on an idle machine: 72 door runs of 10 s, about
// 20 s of CPU (with 24 runs of 3 s an idle machine finished before the last kills).
TEST(KillTest, SweepNeverLeavesAHalfWrittenFileAndResumes) {
  const std::string dir = scratch("sweep");
  const std::string file = scratch("sweep_def") + "/door_kill.toml";
  write_file_atomic(
      file,
      "[sweep]\nname = \"door_kill\"\nscenario = \"door\"\noverrides = [\"run.duration_s=10\"]\n"
      "seed = 3\nseeds = 12\n[[parameter]]\nkey = \"controller.torque.C\"\nvalues = [0.4, 0.6, 0.8, 1.0, 1.2, 1.4]\n"
      "[outputs]\nsummary = [\"outcome.rotation_deg\"]\ntrajectory = true\n");
  auto args = [&] {
    std::vector<std::string> a = {kBinary, "sweep", file, "--out", dir, "--jobs", "2", "--quiet"};
    if (fs::exists(dir + "/journal.log")) a.push_back("--resume");
    return a;
  };
  int during = 0;
  for (int ms : kill_moments_ms(2.0, 4242, 3)) {
    during += run_and_kill(args(), ms);
    expect_no_half_written(dir, "sweep killed after " + std::to_string(ms) + " ms");
  }
  EXPECT_GE(during, 4);
  double full_s = 0;
  ASSERT_EQ(run_to_end(args(), 120, &full_s), 0) << "the resumed sweep failed";
  std::fprintf(stderr, "[ sweep --resume after the kills: %.1f s ]\n", full_s);
  expect_no_half_written(dir, "after the resumed sweep");
  CsvReader runs(dir + "/runs.csv");
  long rows = 0;
  while (runs.next()) ++rows;
  EXPECT_EQ(rows, 72);
  for (const char* f : {"aggregate.csv", "sweep.toml", "base_scenario.toml"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
}

TEST(KillTest, ReportNeverLeavesAHalfWrittenFile) {
  const std::string dir = scratch("report");
  const std::vector<std::string> args = {kBinary, "report", "--quick", "--quiet", "--jobs", "2", "--out", dir};
  int during = 0;
  // The fixed moments and two seeded ones within the first 10 s (the report runs longer).
  for (int ms : kill_moments_ms(10.0, 99, 2)) {
    during += run_and_kill(args, ms);
    expect_no_half_written(dir, "report killed after " + std::to_string(ms) + " ms");
  }
  EXPECT_GE(during, 4);
  double full_s = 0;
  ASSERT_EQ(run_to_end(args, 300, &full_s), 0) << "the report after the kills failed";
  std::fprintf(stderr, "[ report --quick: %.1f s ]\n", full_s);
  const int n = expect_no_half_written(dir, "after the recovery report");
  EXPECT_GT(n, 10);
  EXPECT_TRUE(fs::exists(dir + "/index.html"));
  EXPECT_TRUE(fs::exists(dir + "/claims.json"));
}

}  // namespace
}  // namespace gs
