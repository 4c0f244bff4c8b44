// SPDX-License-Identifier: MIT
// Figure definitions against the real simulator: every built-in figure renders, and the
// simulated tables carry the columns the definitions plot.
#include "reports/figure_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"
#include "render/image/image.h"

namespace gs::reports {
namespace {

TEST(FigureRun, TableHasEveryColumnAndTheTrajectoryHeader) {
  Scenario s = load_scenario("door");
  s.run.duration_s = 0.5;
  RunOptions ro;
  ro.quiet = true;
  ro.keep_rows = true;
  RunResult r = run_scenario(s, ro);
  RunTable t = table_from_rows(r.rows);
  EXPECT_EQ(t.names, run_table_columns());
  // The raw columns are exactly trajectory.csv's, in order.
  std::string raw;
  for (std::size_t i = 0; i < t.names.size() && t.names[i] != "object_theta_deg"; ++i)
    raw += (raw.empty() ? "" : ",") + t.names[i];
  EXPECT_EQ(raw, kTrajectoryColumns);
  ASSERT_EQ(t.rows(), r.rows.size());
  EXPECT_EQ(t.column("t_s").back(), r.rows.back().t_s);
  EXPECT_EQ(t.column("object_theta_rad")[3], r.rows[3].object.theta_rad);
  EXPECT_NEAR(t.column("tilt_deg")[0], 0, 1e-4);  // the door starts vertical
  for (std::size_t i = 0; i < t.rows(); ++i)
    EXPECT_EQ(t.column("regather")[i], r.rows[i].mode == Mode::regather ? 1.0 : 0.0);
}

TEST(FigureRun, QuickCapsDurationAndSeeds) {
  FigureSpec spec = parse_figure_spec(R"toml(
[figure]
name = "q"
quick_duration_s = 0.25
quick_seeds = 2
[[run]]
id = "a"
scenario = "door"
overrides = ["controller.torque.C=1.0", "run.duration_s=3"]
seed_count = 5
[[panel]]
  [[panel.series]]
  run = "a"
  y = "tilt_deg"
)toml",
                                      "q.toml");
  auto full = figure_jobs(spec, false);
  ASSERT_EQ(full.size(), 5u);
  EXPECT_EQ(full[0].scenario.run.duration_s, 3);
  EXPECT_EQ(full[0].scenario.controller.torque.C, 1.0);
  EXPECT_EQ(full[4].scenario.run.seed, 5u);
  auto quick = figure_jobs(spec, true);
  ASSERT_EQ(quick.size(), 2u);
  EXPECT_EQ(quick[1].scenario.run.duration_s, 0.25);
  EXPECT_EQ(quick[1].seed_index, 1u);
  RunTables tables = run_figure_jobs(quick, {true, 2, true});
  ASSERT_EQ(tables["a"].size(), 2u);
  EXPECT_EQ(tables["a"][0].rows(), tables["a"][1].rows());
  EXPECT_GE(tables["a"][0].rows(), 15u);  // 0.25 s at 60 Hz
}

TEST(FigureRun, BadScenarioNamesTheDefinition) {
  std::string text = R"toml(
[figure]
name = "q"
[[run]]
id = "a"
scenario = "door"
overrides = ["controller.nonsense=1"]
[[panel]]
  [[panel.series]]
  run = "a"
  y = "tilt_deg"
)toml";
  FigureSpec spec = parse_figure_spec(text, "q.toml");
  try {
    figure_jobs(spec, false);
    ADD_FAILURE();
  } catch (const Error& e) {
    std::string w = e.what();
    EXPECT_EQ(w.rfind("q.toml:4: field 'run[1]': run 'a': ", 0), 0u) << w;
    EXPECT_NE(w.find("nonsense"), std::string::npos) << w;
  }
  spec = parse_figure_spec(text.replace(text.find("overrides"), 37, ""), "q.toml");
  spec.runs[0].scenario = "no-such-scenario";
  EXPECT_THROW(figure_jobs(spec, false), Error);
}

TEST(FigureRun, SeveralFiguresInOnePool) {
  const char* text = R"toml(
[figure]
name = "NAME"
quick_duration_s = 0.3
[[run]]
id = "a"
scenario = "door"
overrides = ["CVAL"]
[[panel]]
  [[panel.series]]
  run = "a"
  y = "tilt_deg"
)toml";
  auto spec = [&](const std::string& name, const std::string& c) {
    std::string t = text;
    t.replace(t.find("NAME"), 4, name);
    t.replace(t.find("CVAL"), 4, c);
    return parse_figure_spec(t, name + ".toml");
  };
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("gs_figures_" + std::to_string(::getpid()))).string();
  FigureRunOptions opt{true, 2, true};
  std::vector<FigureSpec> specs = {spec("one", "controller.torque.C=0.5"), spec("two", "object.theta_rad=1.4")};
  std::vector<std::string> files = render_figures(specs, dir, opt);
  EXPECT_EQ(files.size(), 8u);
  // Each figure got its own run (same id "a"), identical to rendering it alone.
  const std::string two = read_file(dir + "/two.csv");
  render_figure(specs[1], dir + "/alone", opt);
  EXPECT_EQ(two, read_file(dir + "/alone/two.csv"));
  EXPECT_NE(read_file(dir + "/one.csv"), two);
  std::filesystem::remove_all(dir);
}

TEST(FigureRun, SimulationErrorsNameTheRun) {
  FigureSpec spec = parse_figure_spec(R"toml(
[figure]
name = "q"
[[run]]
id = "outside"
scenario = "door"
overrides = ["noise.brownian_force_N=1e6", "physics.continuous=false", "run.duration_s=0.1"]
seeds = [4]
[[panel]]
  [[panel.series]]
  run = "outside"
  y = "tilt_deg"
)toml",
                                      "q.toml");
  try {
    render_figure(spec, "/nonexistent-dir-never-created", {false, 1, true});
    ADD_FAILURE();
  } catch (const Error& e) {
    std::string w = e.what();
    EXPECT_EQ(w.rfind("run 'outside' (seed 4, scenario door): ", 0), 0u) << w;
    EXPECT_NE(w.find("left the workspace"), std::string::npos) << w;  // at step 1: 1e6 N kicks robots through the walls
  }
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir-never-created"));
}

class EveryFigure : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFigure, RendersAllFourFiles) {
  FigureSpec spec = load_figure_spec(GetParam());
  // 1.5 s is enough for contact in every task and short for CI; a sweep's statistics need
  // their time window, which its own quick_duration_s covers.
  if (spec.sweeps.empty()) spec.quick_duration_s = 1.5;
  spec.quick_seeds = 2;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("gs_figure_test_" + std::to_string(::getpid()) + "_" + GetParam()))
          .string();
  FigureRunOptions opt;
  opt.quick = true;
  opt.jobs = 2;
  opt.quiet = true;
  std::vector<std::string> files = render_figure(spec, dir, opt);
  ASSERT_EQ(files.size(), 4u);
  for (const char* ext : {".png", ".svg", ".pdf", ".csv"}) {
    std::string p = dir + "/" + spec.name + ext;
    EXPECT_TRUE(std::filesystem::exists(p)) << p;
    EXPECT_GT(std::filesystem::file_size(p), 500u) << p;
  }
  gs::render::Image img = gs::render::read_png(dir + "/" + spec.name + ".png");
  EXPECT_EQ(img.width, 1120);  // 560 pt at 2 px/pt
  // The CSV has one column per plotted series and as many rows as the longest.
  CsvReader csv(dir + "/" + spec.name + ".csv");
  std::size_t series = 0;
  for (const PanelSpec& p : spec.panels) series += p.series.size();
  EXPECT_GT(csv.header().size(), series);
  long rows = 0;
  while (csv.next()) ++rows;
  if (spec.sweeps.empty()) {
    EXPECT_GE(rows, 80);  // 1.5 s at 60 Hz = 91 rows, or fewer for a run that stops early
  } else {
    EXPECT_EQ(rows, static_cast<long>(spec.sweeps[0].values.size()));  // one row per parameter value
  }
  std::filesystem::remove_all(dir);
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> v;
  // The plots; the contact sheets (kind = "sheet") need GL: reports_sheet_gl_test renders them.
  for (const BuiltinFigure& b : builtin_figures())
    if (load_figure_spec(b.name).kind == FigureKind::plot) v.push_back(b.name);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryFigure, ::testing::ValuesIn(builtin_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gs::reports
