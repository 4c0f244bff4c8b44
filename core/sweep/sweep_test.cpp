// SPDX-License-Identifier: MIT
// The sweep engine in-process: file parsing and its errors, expansion, seeds, journal, statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <set>
#include <tuple>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/sweep/journal.h"
#include "core/sweep/mpi.h"
#include "core/sweep/results.h"
#include "core/sweep/sweep.h"
#include "core/sweep/sweep_def.h"

namespace gs::sweep {
namespace {

const char* kBase = R"([sweep]
scenario = "door"
seed = 3
seeds = 2
[[parameter]]
key = "controller.torque.C"
values = [0.5, 1]
[[parameter]]
key = "robots.count"
start = 100
stop = 200
step = 50
[outputs]
summary = ["outcome.rotation_deg"]
)";

std::string error_of(const std::string& text) {
  try {
    parse_sweep(text, "s.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepDef, ProductExpansionOrderAndTypes) {
  SweepDef d = parse_sweep(kBase, "s.toml");
  EXPECT_EQ(d.name, "s");
  ASSERT_EQ(d.parameters.size(), 2u);
  EXPECT_EQ(d.parameters[0].values[1].kind, Value::Kind::real);  // [0.5, 1]: 1 becomes 1.0
  EXPECT_EQ(d.parameters[0].values[1].toml(), "1.0");
  EXPECT_EQ(d.parameters[1].values.size(), 3u);
  EXPECT_EQ(d.parameters[1].values[2].kind, Value::Kind::integer);
  EXPECT_EQ(d.points(), 6u);
  EXPECT_EQ(d.runs(), 12u);
  // First parameter slowest; two seeds per point.
  RunSpec r = run_spec(d, 7);  // point 3 = (C index 1, count index 0)
  EXPECT_EQ(r.point, 3u);
  EXPECT_EQ(r.overrides, (std::vector<std::string>{"controller.torque.C=1.0", "robots.count=100"}));
  EXPECT_EQ(run_spec(d, 5).overrides[1], "robots.count=200");
}

TEST(SweepDef, FloatRangeIsInclusiveWithTolerance) {
  std::string t = R"([sweep]
scenario = "door"
[[parameter]]
key = "controller.torque.C"
start = 0.3
stop = 1.0
step = 0.01
[outputs]
summary = ["outcome.rotation_deg"]
)";
  SweepDef d = parse_sweep(t, "r.toml");
  const auto& v = d.parameters[0].values;
  ASSERT_EQ(v.size(), 71u);  // (1.0 - 0.3) / 0.01 = 69.99999999999999 in doubles
  EXPECT_EQ(v[7].x, 0.37);   // tidied, not 0.37000000000000005
  EXPECT_EQ(v.back().x, 1.0);
  EXPECT_EQ(v.back().csv(), "1");
  EXPECT_EQ(v.back().toml(), "1.0");
}

TEST(SweepDef, ZipPairsValues) {
  std::string t = R"([sweep]
scenario = "door"
combine = "zip"
[[parameter]]
key = "controller.torque.C"
values = [0.5, 0.75]
[[parameter]]
key = "controller.torque.law"
values = ["paper", "original"]
[outputs]
summary = ["outcome.rotation_deg"]
)";
  SweepDef d = parse_sweep(t, "z.toml");
  EXPECT_EQ(d.points(), 2u);
  EXPECT_EQ(run_spec(d, 1).overrides[1], "controller.torque.law=\"original\"");
}

TEST(SweepDef, SeedsDeriveFromSweepSeedAndIndexOnly) {
  SweepDef d = parse_sweep(kBase, "s.toml");
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < d.runs(); ++i) {
    const auto s = run_spec(d, i).seed;
    EXPECT_EQ(s, derived_seed(3, i));
    EXPECT_LT(s, 1ull << 53);
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), d.runs());
  EXPECT_NE(derived_seed(3, 0), derived_seed(4, 0));
  // splitmix64 reference value (first output of the generator seeded with 0).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFull);
}

TEST(SweepDef, ExplicitSeedList) {
  std::string t = std::string(kBase);
  t.replace(t.find("seeds = 2"), 9, "seed_list = [11, 12, 13]");
  SweepDef d = parse_sweep(t, "s.toml");
  EXPECT_EQ(d.runs(), 18u);
  EXPECT_EQ(run_spec(d, 4).seed, 12u);
}

TEST(SweepDef, MalformedFilesNameFileLineAndKey) {
  EXPECT_EQ(error_of("[sweep]\nscenario = 3\n[outputs]\nsummary=['a']\n"),
            "s.toml:2: field 'sweep.scenario': expected a string");
  EXPECT_EQ(error_of("[sweep]\nscenario = 'door'\nspeed = 1\n[outputs]\nsummary=['a']\n"),
            "s.toml:3: field 'sweep.speed': unknown key (expected one of: name, scenario, overrides, combine, seed, "
            "seeds, seed_list)");
  std::string e = error_of(
      "[sweep]\nscenario = 'door'\n[[parameter]]\nkey = 'controller.torque.C'\nstart = 1\nstop = 0\nstep = "
      "0.1\n[outputs]\nsummary=['a']\n");
  EXPECT_NE(e.find("s.toml:7: field 'parameter[0].step': goes away from stop"), std::string::npos) << e;
  e = error_of(
      "[sweep]\nscenario = 'door'\n[[parameter]]\nkey = 'controller.torque.C'\nstart = 0\nstop = 1\nstep = "
      "0\n[outputs]\nsummary=['a']\n");
  EXPECT_NE(e.find("s.toml:7: field 'parameter[0].step': must not be 0"), std::string::npos) << e;
  e = error_of(
      "[sweep]\nscenario = 'door'\n[[parameter]]\nkey = 'controller.torque.C'\nvalues = [0.5, "
      "'x']\n[outputs]\nsummary=['a']\n");
  EXPECT_NE(e.find("s.toml:5: field 'parameter[0].values[1]': all values of a parameter must have one type"),
            std::string::npos)
      << e;
  e = error_of("[sweep]\nscenario = 'door'\n");
  EXPECT_NE(e.find("field 'outputs': missing"), std::string::npos) << e;
  e = error_of("[sweep]\nscenario = 'door'\nseeds = 0\n[outputs]\nsummary=['a']\n");
  EXPECT_NE(e.find("s.toml:3: field 'sweep.seeds'"), std::string::npos) << e;
  e = error_of("[sweep\nscenario = 'door'\n");
  EXPECT_EQ(e.rfind("s.toml:1:", 0), 0u) << e;
  e = error_of(
      "[sweep]\nscenario = 'door'\ncombine = 'zip'\n[[parameter]]\nkey='controller.torque.C'\nvalues=[1.0,2.0]\n"
      "[[parameter]]\nkey='robots.count'\nvalues=[1]\n[outputs]\nsummary=['a']\n");
  EXPECT_NE(e.find("needs equal lengths"), std::string::npos) << e;
  e = error_of("[sweep]\nscenario = 'door'\n[outputs]\nsummary=['a..b']\n");
  EXPECT_NE(e.find("s.toml:4: field 'outputs.summary[0]': 'a..b' is not a dotted path"), std::string::npos) << e;
}

TEST(SweepDef, BadBaseScenarioNamesTheSweepLine) {
  SweepDef d = parse_sweep("[sweep]\n\nscenario = 'nosuch'\n[outputs]\nsummary=['a']\n", "s.toml");
  try {
    resolve_base_scenario(d, "");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.toml:3: field 'sweep.scenario': 'nosuch': unknown scenario", 0), 0u)
        << e.what();
  }
}

TEST(Results, SummaryPathsAndPreflightMessage) {
  nlohmann::json j = {{"outcome",
                       {{"rotation_deg", 12.5},
                        {"reached", true},
                        {"reached_s", nullptr},
                        {"targets", {{{"reached_s", 3.0}}}},
                        {"task", "torque"}}}};
  EXPECT_EQ(summary_value(j, "outcome.rotation_deg"), 12.5);
  EXPECT_EQ(summary_value(j, "outcome.reached"), 1.0);
  EXPECT_TRUE(std::isnan(summary_value(j, "outcome.reached_s")));
  EXPECT_EQ(summary_value(j, "outcome.targets.0.reached_s"), 3.0);
  std::string why;
  EXPECT_TRUE(std::isnan(summary_value(j, "outcome.task", &why)));
  EXPECT_EQ(why, "'outcome.task' is a string, not a number");
  SweepDef d = parse_sweep(
      "[sweep]\nscenario='door'\n[outputs]\nsummary=['outcome.rotation_deg',\n 'outcome.rotaton_deg']\n", "s.toml");
  try {
    check_outputs(d, j);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("s.toml:5: field 'outputs.summary[1]': summary.json has no 'outcome.rotaton_deg' "
                                    "(numeric values of this scenario's summary.json: outcome.reached, ",
                                    0),
        0u)
        << e.what();
  }
}

TEST(Results, QuantilesAndStats) {
  Stats s = summarize({4, 1, 3, 2, NAN}, {0, 0.25, 0.5, 1});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));
  EXPECT_EQ(s.quantiles, (std::vector<double>{1, 1.75, 2.5, 4}));
  Stats one = summarize({7}, {0.5});
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_EQ(one.quantiles[0], 7);
  EXPECT_EQ(quantile_name(0.05), "q5");
  EXPECT_EQ(quantile_name(0.025), "q2.5");
}

TEST(Results, RowsRoundTripWithQuotedErrors) {
  SweepDef d = parse_sweep(kBase, "s.toml");
  RunSpec spec = run_spec(d, 3);
  std::string row = format_row(d, spec, {NAN}, "bad value, \"x\"\nsecond line");
  EXPECT_EQ(row, "3,0.5,150," + std::to_string(spec.seed) + ",error,\"bad value, \"\"x\"\" second line\",");
  RunRow r = parse_row(d, row);
  EXPECT_EQ(r.index, 3u);
  EXPECT_EQ(r.point, 1u);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "bad value, \"x\" second line");
  RunRow ok = parse_row(d, format_row(d, spec, {1.25}, ""));
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.values[0], 1.25);
}

TEST(Journal, PartialAndDamagedLinesAreRejected) {
  std::string text = journal_header("00000000000000ab", 5);
  text += journal_line(journal_payload("0,a", 0.5, "thread0"));
  std::string damaged = journal_line(journal_payload("1,b", 0.5, "thread0"));
  damaged[2] = 'X';  // a flipped byte
  text += damaged;
  text += journal_line(journal_payload("2,c", 0.5, "thread1"));
  const std::size_t good = text.size();
  std::string partial = journal_line(journal_payload("3,d", 0.5, "thread1"));
  text += partial.substr(0, partial.size() - 3);  // killed while writing
  JournalContents j = parse_journal(text, "j.log");
  EXPECT_EQ(j.fingerprint, "00000000000000ab");
  EXPECT_EQ(j.runs, 5u);
  ASSERT_EQ(j.rows.size(), 2u);
  EXPECT_EQ(j.rows.at(0), "0,a");
  EXPECT_EQ(j.rows.at(2), "2,c");
  EXPECT_EQ(j.rejected, 2u);
  EXPECT_EQ(j.valid_bytes, good);
  EXPECT_THROW(parse_journal("garbage\n", "j.log"), Error);
}

// The engine with a stand-in run function: resumes skip journaled runs and the result is the
// same as one uninterrupted pass, whatever the number of threads.
TEST(Engine, ResumeAndThreadCountGiveTheSameRunsCsv) {
  SweepDef d = parse_sweep(kBase, "s.toml");
  const std::string base = "# fake base\n";
  const auto dir = std::filesystem::temp_directory_path() / ("gs_sweep_engine_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::atomic<int> calls{0};
  RunFn fn = [&](std::size_t i, const std::string& w) {
    ++calls;
    RunSpec s = run_spec(d, i);
    return journal_payload(format_row(d, s, {double(i) * 0.5}, i == 5 ? "failed on purpose" : ""), 0.001, w);
  };
  SweepOptions o;
  o.quiet = true;
  o.out_dir = (dir / "a").string();
  o.jobs = 1;
  SweepReport a = execute_sweep(d, kBase, base, o, &fn);
  EXPECT_EQ(a.executed, 12u);
  EXPECT_EQ(a.failed, 1u);
  o.out_dir = (dir / "b").string();
  o.jobs = 2;
  execute_sweep(d, kBase, base, o, &fn);
  EXPECT_EQ(read_file((dir / "a/runs.csv").string()), read_file((dir / "b/runs.csv").string()));
  EXPECT_EQ(read_file((dir / "a/aggregate.csv").string()), read_file((dir / "b/aggregate.csv").string()));
  // Keep the header and 4 runs of a's journal plus a torn line; resume does only the other 8.
  std::string j = read_file((dir / "a/journal.log").string());
  std::size_t cut = 0;
  for (int k = 0; k < 5; ++k) cut = j.find('\n', cut) + 1;
  std::filesystem::create_directories(dir / "c");
  write_file_atomic((dir / "c/journal.log").string(), j.substr(0, cut) + "7,0.5,100,12");
  calls = 0;
  o.out_dir = (dir / "c").string();
  o.resume = true;
  SweepReport c = execute_sweep(d, kBase, base, o, &fn);
  EXPECT_EQ(c.done_before, 4u);
  EXPECT_EQ(c.executed, 8u);
  EXPECT_EQ(calls.load(), 8);
  EXPECT_EQ(read_file((dir / "a/runs.csv").string()), read_file((dir / "c/runs.csv").string()));
  // A different sweep refuses to resume there; a fresh run refuses an existing journal.
  SweepDef other = d;
  other.seed = 99;
  EXPECT_THROW(execute_sweep(other, kBase, base, o, &fn), Error);
  o.resume = false;
  EXPECT_THROW(execute_sweep(d, kBase, base, o, &fn), Error);
  std::filesystem::remove_all(dir);
}

// The example sweep files parse, resolve their base scenario and give the runs they promise.
TEST(SweepDef, ExamplesAreValid) {
  const std::string dir = std::string(GS_SOURCE_ROOT) + "/core/sweep/examples/";
  SweepDef map = load_sweep_file(dir + "door_c_map.toml");
  EXPECT_EQ(map.runs(), 71u * 3u * 100u);
  EXPECT_FALSE(resolve_base_scenario(map, dir).empty());
  SweepDef quick = load_sweep_file(dir + "door_c_quick.toml");
  EXPECT_EQ(quick.runs(), 40u);
  EXPECT_FALSE(resolve_base_scenario(quick, dir).empty());
}

// keys = [...] takes tuples: the group is one factor of the product, its values together.
TEST(SweepDef, GroupOfKeysTakenTogetherIsCrossedWithTheOthers) {
  const char* text = R"([sweep]
scenario = "pose"
[[parameter]]
key = "noise.brownian_force_N"
values = [0, 20]
[[parameter]]
keys = ["controller.pose.x_m", "controller.pose.y_m", "controller.pose.theta_rad"]
values = [[40, 22, 1.0], [50.5, 12, 0.5], [20, 30, 3]]
[[parameter]]
key = "robots.count"
values = [100, 144]
[outputs]
summary = ["outcome.held"]
)";
  SweepDef d = parse_sweep(text, "s.toml");
  ASSERT_EQ(d.parameters.size(), 5u);
  EXPECT_FALSE(d.parameters[1].with_previous);
  EXPECT_TRUE(d.parameters[2].with_previous);
  EXPECT_TRUE(d.parameters[3].with_previous);
  EXPECT_FALSE(d.parameters[4].with_previous);
  EXPECT_EQ(d.points(), 2u * 3u * 2u);                              // not 2 x 3^3 x 2
  EXPECT_EQ(d.parameters[2].values[0].kind, Value::Kind::integer);  // each column keeps its own type
  EXPECT_EQ(d.parameters[3].values[2].toml(), "3.0");               // [1.0, 0.5, 3]: 3 becomes 3.0
  // Point 5 = (noise 0, pose 2, count 144) with the last factor fastest; point 7 = (20, pose 0, 144).
  EXPECT_EQ(run_spec(d, 5).overrides,
            (std::vector<std::string>{"noise.brownian_force_N=0", "controller.pose.x_m=20.0", "controller.pose.y_m=30",
                                      "controller.pose.theta_rad=3.0", "robots.count=144"}));
  EXPECT_EQ(run_spec(d, 7).overrides,
            (std::vector<std::string>{"noise.brownian_force_N=20", "controller.pose.x_m=40.0", "controller.pose.y_m=22",
                                      "controller.pose.theta_rad=1.0", "robots.count=144"}));
  // Every point is a different combination, and every pose appears whole.
  std::set<std::vector<std::string>> seen;
  for (std::size_t i = 0; i < d.runs(); ++i) seen.insert(run_spec(d, i).overrides);
  EXPECT_EQ(seen.size(), 12u);
  // The grouping is part of the fingerprint: the same keys crossed would be other runs.
  SweepDef crossed = d;
  for (auto& p : crossed.parameters) p.with_previous = false;
  EXPECT_NE(fingerprint(d, "base"), fingerprint(crossed, "base"));

  // Errors name the entry.
  auto with = [&](const std::string& group) {
    return error_of("[sweep]\nscenario = \"pose\"\n[[parameter]]\n" + group +
                    "\n[outputs]\nsummary = [\"outcome.held\"]\n");
  };
  std::string e = with("keys = [\"object.x_m\", \"object.y_m\"]\nvalues = [[1, 2], [3]]");
  EXPECT_NE(e.find("s.toml:5: field 'parameter[0].values[1]': has 1 values for 2 keys"), std::string::npos) << e;
  e = with("keys = [\"object.x_m\"]\nvalues = [[1]]");
  EXPECT_NE(e.find("field 'parameter[0].keys': needs at least two keys"), std::string::npos) << e;
  e = with("keys = [\"object.x_m\", \"object.y_m\"]\nstart = 1\nstop = 2\nstep = 1");
  EXPECT_NE(e.find("not start/stop/step"), std::string::npos) << e;
  e = with("key = \"object.x_m\"\nkeys = [\"object.x_m\", \"object.y_m\"]\nvalues = [[1, 2]]");
  EXPECT_NE(e.find("give either key or keys"), std::string::npos) << e;
  e = with("keys = [\"object.x_m\", \"object.x_m\"]\nvalues = [[1, 2]]");
  EXPECT_NE(e.find("'object.x_m' is varied twice"), std::string::npos) << e;
  e = with("keys = [\"object.x_m\", \"object.y_m\"]\nvalues = [[1, 2], [\"a\", 3]]");
  EXPECT_NE(e.find("field 'parameter[0].values[1][0]': all values of a parameter must have one type"),
            std::string::npos)
      << e;
  e = with("keys = [\"object.x_m\", \"run.seed\"]\nvalues = [[1, 2]]");
  EXPECT_NE(e.find("field 'parameter[0].keys[1]': the seed is set by"), std::string::npos) << e;
}

// The pose benchmark's sweep files: the runs they promise, every run's scenario valid (the
// start poses clear of the robots, the goals at least 8 m from every wall).
TEST(SweepDef, PoseBenchmarkIsValid) {
  const std::string dir = std::string(GS_SOURCE_ROOT) + "/core/sweep/examples/";
  const std::pair<const char*, std::size_t> files[] = {
      {"pose_benchmark.toml", 192u}, {"pose_benchmark_printed.toml", 48u}, {"pose_benchmark_naive.toml", 48u}};
  for (const auto& [name, runs] : files) {
    SCOPED_TRACE(name);
    SweepDef d = load_sweep_file(dir + name);
    ASSERT_EQ(d.runs(), runs);
    const std::string base = resolve_base_scenario(d, dir);
    EXPECT_TRUE(parameter_warnings(d, base).empty());
    std::set<std::tuple<double, double, double>> goals;
    std::set<double> noise;
    for (std::size_t i = 0; i < d.runs(); ++i) {
      const Scenario s = run_scenario_of(base, run_spec(d, i));
      EXPECT_EQ(s.run.duration_s, 600.0);
      EXPECT_TRUE(s.run.stop_when_decided);
      const auto g = goal_pose(s.controller);
      ASSERT_TRUE(g.has_value());
      EXPECT_GE(std::min({g->x_m, g->y_m, s.workspace.width_m - g->x_m, s.workspace.height_m - g->y_m}), 8.0);
      EXPECT_GE(g->theta_rad, 0.0);
      EXPECT_LT(g->theta_rad, std::numbers::pi);
      goals.insert({g->x_m, g->y_m, g->theta_rad});
      noise.insert(s.noise.brownian_force_N);
    }
    EXPECT_EQ(goals.size(), 48u);
    EXPECT_EQ(noise.size(), runs == 192u ? 2u : 1u);
  }
  // The two variants of Alg. 2 and Alg. 1.
  const std::string printed = resolve_base_scenario(load_sweep_file(dir + "pose_benchmark_printed.toml"), dir);
  EXPECT_NE(printed.find("variant = \"printed\""), std::string::npos);
  const std::string naive = resolve_base_scenario(load_sweep_file(dir + "pose_benchmark_naive.toml"), dir);
  EXPECT_NE(naive.find("type = \"pose-naive\""), std::string::npos);
}

// Launcher detection decides whether MPI_Init is called at all (never for a plain run).
TEST(Mpi, LauncherDetectionFromTheEnvironment) {
  const char* vars[] = {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK",   "PMI_RANK", "PMI_SIZE",
                        "SLURM_STEP_NUM_TASKS", "SLURM_NTASKS",         "SLURM_PROCID"};
  std::vector<std::pair<std::string, std::string>> saved;
  for (const char* v : vars)
    if (const char* x = std::getenv(v)) saved.emplace_back(v, x);
  for (const char* v : vars) unsetenv(v);
  EXPECT_FALSE(mpi::launched());
  EXPECT_EQ(mpi::launcher_size(), 1);
  EXPECT_FALSE(mpi::srun_without_pmi());
  setenv("SLURM_STEP_NUM_TASKS", "1", 1);  // a one-task srun step is not an MPI launch
  EXPECT_FALSE(mpi::launched());
  EXPECT_FALSE(mpi::srun_without_pmi());
  setenv("SLURM_STEP_NUM_TASKS", "4", 1);  // srun --mpi=none -n 4
  setenv("SLURM_PROCID", "2", 1);
  EXPECT_TRUE(mpi::launched());
  EXPECT_TRUE(mpi::srun_without_pmi());
  EXPECT_EQ(mpi::launcher_size(), 4);
  EXPECT_EQ(mpi::launcher_rank(), 2);
  setenv("PMIX_RANK", "2", 1);  // srun --mpi=pmix -n 4
  EXPECT_TRUE(mpi::launched());
  EXPECT_FALSE(mpi::srun_without_pmi());
  unsetenv("PMIX_RANK");
  setenv("PMI_RANK", "2", 1);  // srun --mpi=pmi2 -n 4
  EXPECT_FALSE(mpi::srun_without_pmi());
  unsetenv("PMI_RANK");
  setenv("OMPI_COMM_WORLD_SIZE", "4", 1);  // mpirun inside salloc (its daemons are srun tasks)
  EXPECT_FALSE(mpi::srun_without_pmi());
  for (const char* v : vars) unsetenv(v);
  setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
  setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  EXPECT_TRUE(mpi::launched());
  EXPECT_EQ(mpi::launcher_size(), 3);
  EXPECT_EQ(mpi::launcher_rank(), 0);
  for (const char* v : vars) unsetenv(v);
  setenv("PMIX_RANK", "1", 1);
  EXPECT_TRUE(mpi::launched());
  for (const char* v : vars) unsetenv(v);
  for (const auto& [k, v] : saved) setenv(k.c_str(), v.c_str(), 1);
}

}  // namespace
}  // namespace gs::sweep
