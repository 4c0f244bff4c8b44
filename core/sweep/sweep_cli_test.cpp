// SPDX-License-Identifier: MIT
// `globalswarm sweep` run as a process: the same runs.csv with --jobs 1 and --jobs 2, a sweep
// killed with SIGKILL and resumed, failing runs recorded, malformed sweep files rejected.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"

namespace {

namespace fs = std::filesystem;
const std::string kBin = GS_GLOBALSWARM_BIN;
const fs::path kWork = GS_SWEEP_TEST_DIR;
const std::string kSmall = std::string(GS_SOURCE_ROOT) + "/core/sweep/testdata/door_small.toml";

struct Result {
  int code = -1;
  std::string out;
};

// Runs the binary with arguments through the shell, stdout and stderr together.
Result run(const std::string& args) {
  Result r;
  const std::string cmd = kBin + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path fresh(const std::string& name) {
  fs::path d = kWork / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

long count_lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(SweepCli, SameRunsCsvWithOneAndTwoJobs) {
  auto a = fresh("jobs1"), b = fresh("jobs2");
  Result r1 = run("sweep " + kSmall + " --out " + a.string() + " --jobs 1");
  ASSERT_EQ(r1.code, 0) << r1.out;
  EXPECT_NE(r1.out.find("6 runs (0 done before, 6 run now on 1 thread, 0 failed)"), std::string::npos) << r1.out;
  Result r2 = run("sweep " + kSmall + " --out " + b.string() + " --jobs 2 --quiet");
  ASSERT_EQ(r2.code, 0) << r2.out;
  EXPECT_EQ(r2.out, "");
  const std::string csv = gs::read_file((a / "runs.csv").string());
  EXPECT_EQ(csv, gs::read_file((b / "runs.csv").string()));
  EXPECT_EQ(gs::read_file((a / "aggregate.csv").string()), gs::read_file((b / "aggregate.csv").string()));
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "run,controller.torque.C,seed,status,error,outcome.rotation_deg,final_object.theta_rad,outcome.max_rotation_deg");
  EXPECT_EQ(count_lines(csv), 7);
  // Real outcomes: the door turned (clockwise, positive rotation_deg) in every run, by different
  // amounts for different seeds (Brownian noise).
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::set<std::string> rotations;
  while (std::getline(in, line)) {
    EXPECT_NE(line.find(",ok,,"), std::string::npos) << line;
    std::string rot = line.substr(line.find(",ok,,") + 5);
    rot = rot.substr(0, rot.find(','));
    EXPECT_GT(std::stod(rot), 0.5) << line;
    rotations.insert(rot);
  }
  EXPECT_EQ(rotations.size(), 6u);
  const std::string agg = gs::read_file((a / "aggregate.csv").string());
  EXPECT_NE(agg.find("point,controller.torque.C,runs,failed,outcome.rotation_deg.n,outcome.rotation_deg.mean,"
                     "outcome.rotation_deg.sd,outcome.rotation_deg.q10,outcome.rotation_deg.q50,"
                     "outcome.rotation_deg.q90,"),
            std::string::npos)
      << agg;
  EXPECT_NE(agg.find("\n0,0.5,3,0,3,"), std::string::npos) << agg;
  EXPECT_NE(agg.find("\n1,0.75,3,0,3,"), std::string::npos) << agg;
  // The plots (reports is linked into the binary).
  for (const char* ext : {".png", ".svg"})
    EXPECT_GT(fs::file_size(a / ("plots/outcome_rotation_deg_vs_controller_torque_C" + std::string(ext))), 1000u);
}

TEST(SweepCli, ResumesADirectoryBegunWithTheOlderScenarioKeys) {
  // testdata/flat_keys_sweep: a sweep file with the flat key controller.C, and the directory
  // globalswarm 0.1.0 left after its first run of two: a base_scenario.toml in the flat keys and
  // a journal whose fingerprint is over that text.
  const fs::path src = fs::path(GS_SOURCE_ROOT) / "core/sweep/testdata/flat_keys_sweep";
  auto dir = fresh("older_keys");
  fs::copy(src / "dir", dir, fs::copy_options::recursive);
  Result r = run("sweep " + (src / "door_two.toml").string() + " --out " + dir.string() + " --resume --jobs 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 runs (1 done before, 1 run now on 1 thread, 0 failed)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("globalswarm: warning: " + (src / "door_two.toml").string() +
                       ":9: field 'controller.C': an old key, read as controller.torque.C\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4) << r.out;  // warning, note, summary, coordinator
  EXPECT_NE(r.out.find("was begun with the older scenario keys"), std::string::npos) << r.out;
  // The run redone now is the run the older binary made.
  EXPECT_EQ(gs::read_file((dir / "runs.csv").string()), gs::read_file((src / "expected_runs.csv").string()));
  // A different base is still refused.
  auto other = fresh("older_keys_other");
  fs::copy(src / "dir", other, fs::copy_options::recursive);
  std::string text = gs::read_file((src / "door_two.toml").string());
  text.replace(text.find("run.duration_s=0.2"), 18, "run.duration_s=0.3");
  const std::string changed = write(kWork / "door_two_changed.toml", text);
  Result bad = run("sweep " + changed + " --out " + other.string() + " --resume --quiet");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("made by a different sweep"), std::string::npos) << bad.out;
}

TEST(SweepCli, KilledSweepResumesWithoutRedoingRuns) {
  // 40 runs of about 20-40 ms each on one thread: long enough to be killed part-way.
  auto ref = fresh("resume_ref"), dir = fresh("resume");
  const std::string sweep = write(kWork / "resume.toml", R"([sweep]
scenario = "door"
overrides = ["run.duration_s=1", "robots.count=64"]
seed = 11
seeds = 10
[[parameter]]
key = "controller.torque.C"
values = [0.5, 0.625, 0.75, 1.0]
[outputs]
summary = ["outcome.rotation_deg", "final_object.x_m"]
)");
  ASSERT_EQ(run("sweep " + sweep + " --out " + ref.string() + " --jobs 1 --quiet").code, 0);

  pid_t pid = fork();
  if (pid == 0) {
    execl(kBin.c_str(), kBin.c_str(), "sweep", sweep.c_str(), "--out", dir.string().c_str(), "--jobs", "1", "--quiet",
          (char*)nullptr);
    _exit(127);
  }
  const fs::path journal = dir / "journal.log";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::exists(journal, ec) && count_lines(gs::read_file(journal.string())) >= 6) break;  // header + 5 runs
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st)) << "the sweep ended before it could be killed";
  std::string before = gs::read_file(journal.string());
  const long done = count_lines(before) - 1;
  ASSERT_GE(done, 5);
  ASSERT_LT(done, 40) << "the sweep finished before the kill";
  EXPECT_FALSE(fs::exists(dir / "runs.csv"));  // rebuilt only every 10 s and at the end
  // As if the kill had come in the middle of a write: a torn last line.
  before = before.substr(0, before.rfind('\n') + 1);
  { std::ofstream(journal, std::ios::app) << "17,0.625,123456,ok,,1.5"; }

  Result r = run("sweep " + sweep + " --out " + dir.string() + " --resume --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("ignored 1 incomplete or damaged line(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("40 runs (" + std::to_string(done) + " done before, " + std::to_string(40 - done) + " run now"),
            std::string::npos)
      << r.out;
  const std::string after = gs::read_file(journal.string());
  EXPECT_EQ(after.substr(0, before.size()), before);  // finished runs kept, torn line cut
  EXPECT_EQ(count_lines(after), 41);                  // every run exactly once
  EXPECT_EQ(gs::read_file((dir / "runs.csv").string()), gs::read_file((ref / "runs.csv").string()));
  // Resuming a finished sweep runs nothing.
  Result again = run("sweep " + sweep + " --out " + dir.string() + " --resume");
  EXPECT_NE(again.out.find("40 runs (40 done before, 0 run now"), std::string::npos) << again.out;
  // Without --resume an existing sweep directory is refused.
  Result refuse = run("sweep " + sweep + " --out " + dir.string());
  EXPECT_EQ(refuse.code, 2);
  EXPECT_NE(refuse.out.find("already holds a sweep"), std::string::npos) << refuse.out;
}

TEST(SweepCli, FailingRunIsRecordedAndTheOthersComplete) {
  auto dir = fresh("failing");
  const std::string sweep = write(kWork / "failing.toml", R"([sweep]
scenario = "door"
overrides = ["run.duration_s=0.5"]
[[parameter]]
key = "robots.count"
values = [30, -4, 50]
[outputs]
summary = ["outcome.rotation_deg"]
)");
  Result r = run("sweep " + sweep + " --out " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("3 runs (0 done before, 3 run now on 2 threads, 1 failed)"), std::string::npos) << r.out;
  const std::string csv = gs::read_file((dir / "runs.csv").string());
  std::istringstream in(csv);
  std::string h, r0, r1, r2;
  std::getline(in, h), std::getline(in, r0), std::getline(in, r1), std::getline(in, r2);
  EXPECT_EQ(r0.rfind("0,30,", 0), 0u);
  EXPECT_NE(r0.find(",ok,,"), std::string::npos);
  EXPECT_EQ(r1.rfind("1,-4,", 0), 0u);
  EXPECT_NE(r1.find(",error,"), std::string::npos) << r1;
  EXPECT_NE(r1.find("robots.count"), std::string::npos) << r1;  // the scenario validator's message
  EXPECT_EQ(r1.back(), ',');                                    // no outcome value
  EXPECT_NE(r2.find(",ok,,"), std::string::npos);
  EXPECT_NE(gs::read_file((dir / "aggregate.csv").string()).find("\n1,-4,1,1,0,,,"), std::string::npos);
}

TEST(SweepCli, TrajectoryOutputWritesEachRunsFiles) {
  auto dir = fresh("trajectory");
  const std::string sweep = write(kWork / "trajectory.toml", R"([sweep]
scenario = "door"
overrides = ["run.duration_s=0.5", "robots.count=40"]
seeds = 2
[outputs]
summary = ["final_object.x_m", "steps"]
trajectory = true
)");
  Result r = run("sweep " + sweep + " --out " + dir.string() + " --jobs 2 --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = gs::read_file((dir / "runs.csv").string());
  for (int i = 0; i < 2; ++i) {
    const fs::path run = dir / "runs" / ("00000" + std::to_string(i));
    for (const char* f : {"trajectory.csv", "robots.csv", "scenario.toml", "summary.json"})
      EXPECT_TRUE(fs::exists(run / f)) << run / f;
    // 0.5 s at 60 Hz: 30 steps plus the start row.
    EXPECT_EQ(count_lines(gs::read_file((run / "trajectory.csv").string())), 32);
    const std::string summary = gs::read_file((run / "summary.json").string());
    EXPECT_NE(summary.find("\"steps\": 30"), std::string::npos) << summary;
    // The row's seed is the one the run used.
    std::istringstream in(csv);
    std::string line;
    for (int k = 0; k <= i + 1; ++k) std::getline(in, line);
    const std::string seed = line.substr(line.find(',') + 1, line.find(",ok") - line.find(',') - 1);
    EXPECT_NE(summary.find("\"seed\": " + seed), std::string::npos) << line << "\n" << summary;
    EXPECT_EQ(line.substr(line.rfind(',') + 1), "30");
  }
}

TEST(SweepCli, MalformedSweepFilesGiveTheirMessages) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"[sweep]\nscenario = 'door'\n[[parameter]]\nkey = 'controller.torque.C'\nstart = 0.5\nstop = 1.0\n[outputs]\n"
       "summary = ['outcome.rotation_deg']\n",
       "bad1.toml:3: field 'parameter[0].step': missing"},
      {"[sweep]\nscenario = 'door'\n[outputs]\nsummary = ['outcome.rotation_dge']\n",
       "bad2.toml:4: field 'outputs.summary[0]': summary.json has no 'outcome.rotation_dge'"},
      {"[sweep]\nscenario = 'dor'\n[outputs]\nsummary = ['outcome.rotation_deg']\n",
       "bad3.toml:2: field 'sweep.scenario': 'dor': unknown scenario"},
      {"[sweep]\nscenario = 'door'\noverrides = ['physics.dt_s=abc']\n[outputs]\nsummary = ['steps']\n",
       "bad4.toml:2: field 'sweep.scenario': 'door': "},
      {"[sweep]\nscenario = 'door'\n[[parameter]]\nkey = 'controller.torque.C'\nvalues = []\n[outputs]\nsummary = "
       "['steps']\n",
       "bad5.toml:5: field 'parameter[0].values': is empty"},
      {"[sweep]\nscenario = 'door'\n[outputs]\nsummary = ['steps']\n[aggregate]\nquantiles = [0.5, 1.5]\n",
       "bad6.toml:6: field 'aggregate.quantiles[1]': 1.5 is not a probability"},
      {"[sweep]\nscenario = 'door'\nseeds = 'many'\n[outputs]\nsummary = ['steps']\n",
       "bad7.toml:3: field 'sweep.seeds': expected an integer"},
  };
  int k = 0;
  for (const auto& c : cases) {
    ++k;
    const std::string f = write(kWork / "bad" / ("bad" + std::to_string(k) + ".toml"), c.text);
    Result r = run("sweep " + f + " --out " + fresh("bad_out" + std::to_string(k)).string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("globalswarm: error: " + (kWork / "bad").string() + "/" + c.message), std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(kWork / ("bad_out" + std::to_string(k)) / "runs.csv"));
  }
}

}  // namespace
