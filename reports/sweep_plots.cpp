// SPDX-License-Identifier: MIT
#include "reports/sweep_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/atomic_file.h"
#include "reports/plot/render.h"

namespace gs::reports {
namespace {

std::string file_part(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return o;
}

const plot::Color kColors[] = {plot::colors::matlab_blue, plot::colors::red,     plot::colors::green,
                               plot::colors::orange,      plot::colors::magenta, plot::colors::cyan};

}  // namespace

plot::Figure sweep_figure(const sweep::SweepResults& r, std::size_t output, std::size_t parameter) {
  const sweep::SweepDef& d = *r.def;
  plot::Figure fig;
  const auto& pdef = d.parameters[parameter];
  if (!pdef.values.front().number() || pdef.values.size() < 2) return fig;

  // Group key: the values of the other parameters (text); inside a group, x -> outcome values.
  std::map<std::string, std::map<double, std::vector<double>>> groups;
  std::vector<std::string> order;
  for (const auto& run : r.runs) {
    if (!run.ok || !std::isfinite(run.values[output])) continue;
    const auto vals = sweep::point_values(d, run.point);
    std::string key;
    for (std::size_t k = 0; k < vals.size(); ++k)
      if (k != parameter) key += fmt::format("{}{} = {}", key.empty() ? "" : ", ", d.parameters[k].key, vals[k].csv());
    if (!groups.count(key)) order.push_back(key);
    groups[key][*vals[parameter].number()].push_back(run.values[output]);
  }
  if (groups.size() > kMaxSweepGroups) {  // too many lines: the marginal mean over the others
    std::map<double, std::vector<double>> all;
    for (auto& [k, g] : groups)
      for (auto& [x, v] : g) all[x].insert(all[x].end(), v.begin(), v.end());
    groups.clear();
    order = {"all runs"};
    groups["all runs"] = std::move(all);
  }
  const std::string out = d.outputs[output].path;
  auto& panel = fig.add_panel();
  panel.x.label = pdef.key;
  panel.y.label = out;
  panel.x.csv_name = file_part(pdef.key);
  panel.y.csv_name = file_part(out);
  panel.grid = true;
  panel.legend = groups.size() > 1 ? plot::LegendPosition::upper_right : plot::LegendPosition::none;
  std::size_t c = 0;
  for (const auto& key : order) {
    const auto& g = groups[key];
    std::vector<double> x, mean, lo, hi;
    for (const auto& [xv, v] : g) {
      sweep::Stats s = sweep::summarize(v, {});
      x.push_back(xv);
      mean.push_back(s.mean);
      const double sd = std::isfinite(s.sd) ? s.sd : 0.0;
      lo.push_back(s.mean - sd);
      hi.push_back(s.mean + sd);
    }
    const plot::Color col = kColors[c++ % std::size(kColors)];
    const std::string label = key.empty() || key == "all runs" ? (groups.size() > 1 ? key : "mean") : key;
    auto& band = panel.add_band(label + " ± sd", x, lo, hi, {col.r, col.g, col.b, 0.2});
    band.in_legend = false;
    auto& line = panel.add_line(groups.size() > 1 ? label : "", x, mean, plot::Stroke{col, 1.5});
    line.markers = true;
  }
  fig.title = fmt::format("{}: {} against {} (mean ± sd over runs)", d.name, out, pdef.key);
  if (panel.lines.empty()) fig.panels.clear();
  return fig;
}

std::vector<std::string> write_sweep_plots(const sweep::SweepResults& r) {
  std::vector<std::string> paths;
  const sweep::SweepDef& d = *r.def;
  for (std::size_t p = 0; p < d.parameters.size(); ++p)
    for (std::size_t o = 0; o < d.outputs.size(); ++o) {
      plot::Figure fig = sweep_figure(r, o, p);
      if (fig.panels.empty()) continue;
      make_dirs(r.out_dir + "/plots");
      const std::string base =
          fmt::format("{}/plots/{}_vs_{}", r.out_dir, file_part(d.outputs[o].path), file_part(d.parameters[p].key));
      for (const char* ext : {".png", ".svg"}) {
        plot::save(fig, base + ext);
        paths.push_back(base + ext);
      }
    }
  return paths;
}

namespace {
const sweep::ResultWriterRegistrar kRegistrar{sweep::ResultWriter{"plots", &write_sweep_plots}};
}  // namespace

}  // namespace gs::reports
