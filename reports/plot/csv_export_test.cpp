// SPDX-License-Identifier: MIT
#include "reports/plot/csv_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/error.h"

namespace gs::plot {
namespace {

TEST(CsvColumnName, FromLabelOrExplicit) {
  Axis a;
  a.label = "Time (s)";
  EXPECT_EQ(csv_column_name(a, "x"), "time_s");
  a.label = "Length (m)";
  EXPECT_EQ(csv_column_name(a, "x"), "length_m");
  a.label = "θ (Degree)";
  EXPECT_EQ(csv_column_name(a, "y"), "θ_degree");
  a.label = "";
  EXPECT_EQ(csv_column_name(a, "y"), "y");
  a.csv_name = "theta_deg";
  EXPECT_EQ(csv_column_name(a, "y"), "theta_deg");
}

TEST(FigureCsv, SharedXOneColumn) {
  Figure f;
  Panel& p = f.add_panel();
  p.x.label = "Time (s)";
  p.y.csv_name = "theta_deg";
  p.add_line("C = L", {0, 0.5, 1}, {0, 1.25, 2.5});
  p.add_line("C = 5L/8", {0, 0.5, 1}, {0, 3, 6});
  p.add_band("sd", {0, 0.5, 1}, {-1, -1, -1}, {1, 2, 3});
  p.add_hline(30, "Goal");
  p.add_span(0.2, 0.4, "regather");
  p.add_span(0.6, 0.9, "regather");
  EXPECT_EQ(figure_csv(f),
            "time_s,C = L: theta_deg,C = 5L/8: theta_deg,sd: theta_deg lower,sd: theta_deg upper,"
            "Goal: theta_deg,regather: time_s start,regather: time_s end\n"
            "0,0,0,-1,1,30,0.2,0.4\n"
            "0.5,1.25,3,-1,2,,0.6,0.9\n"
            "1,2.5,6,-1,3,,,\n");
}

TEST(FigureCsv, SeparateXColumnsAndPanels) {
  Figure f;
  for (const char* y : {"X (m)", "Y (m)"}) {
    Panel& p = f.add_panel();
    p.x.label = "Time (s)";
    p.y.label = y;
    p.add_line("Goal", {0, 1}, {40, 40});
    p.add_line("COM, \"raw\"", {0, 1, 2}, {10, 11, 12.125});
  }
  EXPECT_EQ(figure_csv(f),
            "Goal: time_s (panel 1),Goal: x_m,\"COM, \"\"raw\"\": time_s (panel 1)\",\"COM, \"\"raw\"\": x_m\","
            "Goal: time_s (panel 2),Goal: y_m,\"COM, \"\"raw\"\": time_s (panel 2)\",\"COM, \"\"raw\"\": y_m\"\n"
            "0,40,0,10,0,40,0,10\n"
            "1,40,1,11,1,40,1,11\n"
            ",,2,12.125,,,2,12.125\n");
}

TEST(FigureCsv, DuplicateNamesGetThePanel) {
  Figure f;
  for (int i = 0; i < 2; ++i) f.add_panel().add_line("a", {0, 1}, {1.0 * i, 2.0 * i});
  std::string csv = figure_csv(f);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,a: y (panel 1),a: y (panel 2)");
}

TEST(FigureCsv, WrittenAtomicallyAndReadable) {
  auto dir = std::filesystem::temp_directory_path() / ("gs_plot_csv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Figure f;
  Panel& p = f.add_panel();
  p.x.csv_name = "t_s";
  p.y.csv_name = "theta_deg";
  std::vector<double> t, th;
  for (int i = 0; i < 100; ++i) {
    t.push_back(i / 60.0);
    th.push_back(std::sin(i * 0.1) * 30);
  }
  p.add_line("run", t, th);
  const std::string path = (dir / "fig.csv").string();
  write_figure_csv(f, path);
  CsvReader r(path);
  int ct = r.require("t_s"), cy = r.require("run: theta_deg");
  int rows = 0;
  while (r.next()) {
    EXPECT_EQ(r.number(ct), t[rows]);  // shortest round-trip form: exact
    EXPECT_EQ(r.number(cy), th[rows]);
    ++rows;
  }
  EXPECT_EQ(rows, 100);
  f.panels[0].lines[0].y[3] = std::nan("");
  EXPECT_THROW(write_figure_csv(f, (dir / "bad.csv").string()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gs::plot
