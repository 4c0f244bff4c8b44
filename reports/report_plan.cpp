// SPDX-License-Identifier: MIT
#include "reports/report_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace gs::reports::detail {

namespace {

/// Each sheet's runs: from a claim run's folder when one has the same resolved scenario, else a
/// job of its own into runs_dir/<sheet>-<run id>/. `known` maps a resolved scenario's TOML to
/// the folder that holds it.
void plan_sheets(const std::vector<FigureSpec>& specs, bool quick, const std::string& runs_dir,
                 std::map<std::string, std::string>& known, ReportPlan& plan) {
  for (const FigureSpec& spec : specs) {
    if (spec.kind != FigureKind::sheet) continue;
    PageSheet ps{&spec, std::vector<std::string>(spec.runs.size())};
    for (FigureJob& j : figure_jobs(spec, quick)) {
      std::size_t i = 0;
      while (spec.runs[i].id != j.run_id) ++i;
      if (auto it = known.find(to_toml(j.scenario)); it != known.end()) {
        ps.run_dirs[i] = it->second;
        continue;
      }
      const std::string name = fmt::format("{}-{}", spec.name, j.run_id);
      ps.run_dirs[i] = j.out_dir = runs_dir + "/" + name;
      plan.run_dirs.push_back(j.out_dir);
      known.emplace(to_toml(j.scenario), j.out_dir);
      plan.sheet_only_runs.push_back({name, j.scenario, spec.runs[i].overrides});
      j.run_id = "sheets/" + name;
      plan.jobs.push_back(std::move(j));
    }
    plan.sheets.push_back(std::move(ps));
  }
}

}  // namespace

ReportPlan plan_report(const std::vector<FigureSpec>& specs, const std::vector<ClaimRun>& claim_list, bool quick,
                       const std::string& runs_dir) {
  ReportPlan plan;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind != FigureKind::plot) continue;
    for (FigureJob& j : figure_jobs(specs[i], quick)) {
      j.run_id = fmt::format("f{}/{}", i, j.run_id);
      plan.jobs.push_back(std::move(j));
    }
  }
  std::map<std::string, std::string> known;  // resolved scenario TOML -> folder
  for (const ClaimRun& c : claim_list) {
    const std::string dir = runs_dir + "/" + c.name;
    plan.run_dirs.push_back(dir);
    plan.jobs.push_back(FigureJob{"claims/" + c.name, 0, c.scenario, dir});
    known.emplace(to_toml(c.scenario), dir);
  }
  plan_sheets(specs, quick, runs_dir, known, plan);
  std::stable_sort(plan.jobs.begin(), plan.jobs.end(), [](const FigureJob& a, const FigureJob& b) {
    return a.scenario.run.duration_s * a.scenario.robots.count > b.scenario.run.duration_s * b.scenario.robots.count;
  });
  return plan;
}

std::vector<RunTables> tables_by_figure(RunTables& tables, std::size_t n_specs) {
  std::vector<RunTables> per(n_specs);
  for (auto& [key, v] : tables) {
    if (key.rfind("f", 0) != 0) continue;
    const std::size_t slash = key.find('/');
    per[std::stoul(key.substr(1, slash - 1))][key.substr(slash + 1)] = std::move(v);
  }
  tables.clear();
  return per;
}

}  // namespace gs::reports::detail
