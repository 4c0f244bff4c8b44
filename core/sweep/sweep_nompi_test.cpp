// SPDX-License-Identifier: MIT
// The sweep engine as a build without MPI has it (GS_WITH_MPI=OFF): this test links mpi_off.cpp
// instead of mpi_on.cpp, so the no-MPI path is built and tested in every build, MPI or not.
// A local sweep must run as usual; a launch by mpirun/mpiexec/srun with more than one rank must
// be refused on every rank, before DIR is touched (each rank would otherwise run the whole sweep
// into the same DIR), with a message that names the fix.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario.h"
#include "core/sweep/mpi.h"
#include "core/sweep/sweep.h"
#include "core/sweep/sweep_def.h"

namespace gs::sweep {
namespace {

namespace fs = std::filesystem;

// Every variable the launcher detection reads (mpi_env.cpp). Cleared for each test and restored
// after it, so that the test behaves the same when ctest itself runs under a launcher.
const char* const kLauncherVars[] = {
    "OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK",   "PMI_RANK", "PMI_SIZE",
    "SLURM_STEP_NUM_TASKS", "SLURM_NTASKS",         "SLURM_PROCID"};

class SweepNoMpi : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v : kLauncherVars)
      if (const char* x = std::getenv(v)) saved_.emplace_back(v, x);
    clear();
    work_ = fs::temp_directory_path() / ("gs_sweep_nompi_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
    // 2 values of C x 2 seeds of the door, 64 noisy robots for 1.5 s: 4 short runs.
    sweep_ = (work_ / "tiny.toml").string();
    write_file_atomic(sweep_, R"([sweep]
scenario = "door"
overrides = ["run.duration_s=1.5", "robots.count=64", "noise.brownian_force_N=20"]
seed = 5
seeds = 2
[[parameter]]
key = "controller.torque.C"
values = [0.5, 1.0]
[outputs]
summary = ["steps", "outcome.rotation_deg"]
)");
  }
  void TearDown() override {
    clear();
    for (const auto& [k, v] : saved_) setenv(k.c_str(), v.c_str(), 1);
    fs::remove_all(work_);
  }
  static void clear() {
    for (const char* v : kLauncherVars) unsetenv(v);
  }
  SweepOptions options(const std::string& dir, int jobs) const {
    SweepOptions o;
    o.out_dir = (work_ / dir).string();
    o.jobs = jobs;
    o.quiet = true;
    return o;
  }
  std::string refusal(const std::string& dir) const {
    try {
      run_sweep_file(sweep_, options(dir, 1));
    } catch (const Error& e) {
      return e.what();
    }
    return "(not refused)";
  }

  fs::path work_;
  std::string sweep_;
  std::vector<std::pair<std::string, std::string>> saved_;
};

TEST_F(SweepNoMpi, IsBuiltWithoutMpiAndCannotStartASession) {
  EXPECT_FALSE(mpi::built());
  try {
    mpi::Session s;
    ADD_FAILURE() << "a Session started without MPI";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("built without MPI"), std::string::npos) << e.what();
  }
}

TEST_F(SweepNoMpi, LocalSweepRunsOnThreadsAndUnderAOneRankLaunch) {
  SweepReport r1 = run_sweep_file(sweep_, options("jobs1", 1));
  EXPECT_EQ(r1.runs, 4u);
  EXPECT_EQ(r1.executed, 4u);
  EXPECT_EQ(r1.failed, 0u);
  EXPECT_EQ(r1.executor, "1 thread");
  SweepReport r2 = run_sweep_file(sweep_, options("jobs2", 2));
  EXPECT_EQ(r2.executed, 4u);
  EXPECT_EQ(r2.executor, "2 threads");
  // `mpirun -n 1` is one process: nothing is duplicated, so it runs locally.
  setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  ASSERT_TRUE(mpi::launched());
  SweepReport r3 = run_sweep_file(sweep_, options("n1", 2));
  EXPECT_EQ(r3.executed, 4u);

  const std::string csv = read_file((work_ / "jobs1/runs.csv").string());
  EXPECT_EQ(csv, read_file((work_ / "jobs2/runs.csv").string()));
  EXPECT_EQ(csv, read_file((work_ / "n1/runs.csv").string()));
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "run,controller.torque.C,seed,status,error,steps,outcome.rotation_deg");
  // Each row: its index, C, the seed derived from the sweep seed and the index, ok, and the
  // outcome: 1.5 s at the scenario's time step, and a door pushed open (clockwise: positive) by
  // a different angle in each run (other C, other seed of the Brownian noise).
  SweepDef def = parse_sweep(read_file(sweep_), sweep_);
  ScenarioWarnings unread;  // the base holds every controller's table
  const Scenario base = load_scenario_text(resolve_base_scenario(def, work_.string()), "door", {}, &unread);
  const long steps = std::lround(1.5 / base.physics.dt_s);
  std::set<double> rotations;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(std::getline(in, line)) << csv;
    const std::string head = std::to_string(i) + "," + (i < 2 ? "0.5" : "1") + "," +
                             std::to_string(derived_seed(5, std::uint64_t(i))) + ",ok,," + std::to_string(steps) + ",";
    ASSERT_EQ(line.substr(0, head.size()), head) << line;
    const double rotation_deg = std::stod(line.substr(head.size()));
    EXPECT_GT(rotation_deg, 0.1) << line;
    EXPECT_LT(rotation_deg, 30.0) << line;
    rotations.insert(rotation_deg);
  }
  EXPECT_FALSE(std::getline(in, line)) << "more than 4 rows: " << csv;
  EXPECT_EQ(rotations.size(), 4u) << csv;
}

TEST_F(SweepNoMpi, MultiRankLaunchIsRefusedOnEveryRankBeforeDirIsTouched) {
  struct Launch {
    const char* what;
    std::vector<std::pair<const char*, const char*>> env;
    const char* rank_of;
  };
  const std::vector<Launch> launches = {
      {"mpirun -n 3, rank 0", {{"OMPI_COMM_WORLD_SIZE", "3"}, {"OMPI_COMM_WORLD_RANK", "0"}}, "rank 0 of 3"},
      {"mpirun -n 3, rank 2", {{"OMPI_COMM_WORLD_SIZE", "3"}, {"OMPI_COMM_WORLD_RANK", "2"}}, "rank 2 of 3"},
      {"srun --mpi=pmix -n 3",
       {{"PMIX_RANK", "1"}, {"SLURM_STEP_NUM_TASKS", "3"}, {"SLURM_PROCID", "1"}},
       "rank 1 of 3"},
      {"srun --mpi=none -n 4", {{"SLURM_STEP_NUM_TASKS", "4"}, {"SLURM_PROCID", "3"}}, "rank 3 of 4"},
      {"mpiexec (MPICH) -n 2", {{"PMI_RANK", "0"}, {"PMI_SIZE", "2"}}, "rank 0 of 2"},
  };
  for (const auto& l : launches) {
    clear();
    for (const auto& [k, v] : l.env) setenv(k, v, 1);
    const std::string dir = "refused";
    const std::string msg = refusal(dir);
    const std::string out = (work_ / dir).string();
    EXPECT_NE(msg.find(std::string("sweep: this is ") + l.rank_of + " of an MPI launch"), std::string::npos)
        << l.what << ": " << msg;
    EXPECT_NE(msg.find("built without MPI: every rank would run the whole sweep into " + out), std::string::npos)
        << l.what << ": " << msg;
    EXPECT_NE(msg.find("-DGS_WITH_MPI=ON"), std::string::npos) << l.what << ": " << msg;
    EXPECT_NE(msg.find("globalswarm sweep " + sweep_ + " --out " + out + " --jobs N"), std::string::npos)
        << l.what << ": " << msg;
    EXPECT_FALSE(fs::exists(out)) << l.what << ": DIR was created";
  }
  // A one-task srun step is not an MPI launch at all.
  clear();
  setenv("SLURM_STEP_NUM_TASKS", "1", 1);
  setenv("SLURM_NTASKS", "3", 1);
  EXPECT_FALSE(mpi::launched());
  EXPECT_EQ(run_sweep_file(sweep_, options("srun1", 1)).executed, 4u);
}

}  // namespace
}  // namespace gs::sweep
