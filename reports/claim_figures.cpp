// SPDX-License-Identifier: MIT
#include "reports/claim_figures.h"

#include <fmt/format.h>

namespace gs::reports {

plot::Figure door_band_figure(const nlohmann::json& claims) {
  const nlohmann::json& door = claims.at("door");
  const nlohmann::json& sw = door.at("sweep");
  const double level = claims.at("statistics").at("level").get<double>();
  const auto c = sw.at("c").get<std::vector<double>>();
  plot::Figure fig;
  fig.title = fmt::format("The door: turning rate against the pushing point C ({} seeds per C, Brownian noise {} N)",
                          sw.at("n").get<int>(), door.at("brownian_force_N").get<double>());
  plot::Panel& p = fig.add_panel();
  p.x.label = "C (fraction of the door length L from the pivot)";
  p.x.csv_name = "C_over_L";
  p.y.label = "turning rate (°/s)";
  p.y.csv_name = "rate_deg_per_s";
  p.grid = true;
  p.legend = plot::LegendPosition::lower_left;
  const double lo = sw.at("optimum_lo").get<double>(), hi = sw.at("optimum_hi").get<double>();
  if (hi > lo)  // else every resample chose the same C: the line below marks it
    p.add_span(lo, hi, fmt::format("optimum's {:.0f} % bootstrap interval", 100 * level), plot::Color{0, 0.6, 0, 0.15});
  p.add_band(fmt::format("{:.0f} % t interval of the mean", 100 * level), c, sw.at("lo").get<std::vector<double>>(),
             sw.at("hi").get<std::vector<double>>(), plot::Color{0, 0.447, 0.741, 0.25});
  plot::LineSeries& mean =
      p.add_line("mean over seeds", c, sw.at("mean").get<std::vector<double>>(), {plot::colors::matlab_blue, 1.5});
  mean.markers = true;
  mean.marker_size_pt = 3;
  p.add_vline(sw.at("optimum_c").get<double>(), fmt::format("optimum C = {:.3f} L", sw.at("optimum_c").get<double>()),
              {plot::colors::green, 1.5, plot::Dash::dashed});
  std::vector<double> px, py;
  std::string labels;  // no commas: the CSV's column names stay unquoted
  for (const auto& pt : door.at("points")) {
    px.push_back(pt.at("c").get<double>());
    py.push_back(pt.at("rate_deg_per_s").at("mean").get<double>());
    labels += (labels.empty() ? "" : " · ") + pt.at("label").get<std::string>();
  }
  p.add_scatter("pushing points (" + labels + ")", px, py, plot::colors::red, plot::Marker::square);
  return fig;
}

}  // namespace gs::reports
