// SPDX-License-Identifier: MIT
// The fit report: CSVs of every plotted series and an HTML page with inline SVG plots (fit may
// depend only on core, so it draws its own simple plots instead of using reports/plot).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/html.h"
#include "fit/fit.h"

namespace gs::fit {
namespace {

std::string num(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::string(); }

struct Series {
  std::vector<double> x, y;
  std::string colour;
  bool dots = false;
};

// A plain SVG line/scatter plot with axis ranges and labels.
std::string svg_plot(const std::vector<Series>& series, const std::string& title, const std::string& xl,
                     const std::string& yl, bool equal_axes = false) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      }
  if (!(x1 > x0)) x0 -= 1, x1 += 1;
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  if (equal_axes) {
    const double span = std::max(x1 - x0, y1 - y0), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    x0 = cx - span / 2, x1 = cx + span / 2, y0 = cy - span / 2, y1 = cy + span / 2;
  }
  const double W = 420, H = 300, L = 60, B = 40, T = 25, R = 10;
  auto px = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - B - T); };
  std::string o = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-size='11'>", W, H);
  o +=
      fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='none' stroke='#888'/>", L, T, W - L - R, H - B - T);
  o += fmt::format("<text x='{}' y='15' text-anchor='middle' font-size='13'>{}</text>", W / 2, title);
  o += fmt::format("<text x='{}' y='{}' text-anchor='middle'>{}</text>", (W + L) / 2, H - 5, xl);
  o +=
      fmt::format("<text x='12' y='{}' transform='rotate(-90 12 {})' text-anchor='middle'>{}</text>", H / 2, H / 2, yl);
  o += fmt::format("<text x='{}' y='{}'>{:.4g}</text><text x='{}' y='{}' text-anchor='end'>{:.4g}</text>", L,
                   H - B + 14, x0, W - R, H - B + 14, x1);
  o += fmt::format(
      "<text x='{}' y='{}' text-anchor='end'>{:.4g}</text><text x='{}' y='{}' text-anchor='end'>{:.4g}</text>", L - 3,
      H - B, y0, L - 3, T + 10, y1);
  for (const auto& s : series) {
    if (s.dots) {
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          o += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='1.3' fill='{}'/>", px(s.x[i]), py(s.y[i]), s.colour);
    } else {
      o += fmt::format("<polyline fill='none' stroke='{}' stroke-width='1.2' points='", s.colour);
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) o += fmt::format("{:.1f},{:.1f} ", px(s.x[i]), py(s.y[i]));
      o += "'/>";
    }
  }
  return o + "</svg>\n";
}

std::string histogram(const std::vector<double>& v, const std::string& title) {
  if (v.empty()) return "<p>no residuals</p>";
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  const double lo = s[s.size() / 200], hi = s[s.size() - 1 - s.size() / 200];
  const int nb = 40;
  std::vector<double> cx, cy;
  std::vector<double> count(nb, 0);
  for (double x : v) {
    int b = int((x - lo) / (hi - lo + 1e-300) * nb);
    if (b >= 0 && b < nb) count[std::size_t(b)] += 1;
  }
  for (int b = 0; b < nb; ++b) {
    const double a = lo + (hi - lo) * b / nb, e = lo + (hi - lo) * (b + 1) / nb;
    cx.insert(cx.end(), {a, a, e, e});
    cy.insert(cy.end(), {0, count[std::size_t(b)], count[std::size_t(b)], 0});
  }
  return svg_plot({{cx, cy, "#1f77b4"}}, title, "residual (m)", "count");
}

}  // namespace

// The predictive check on the held-out windows (FitOptions::holdout_s): holdout.csv, and the
// errors against the time since each window's start (the prediction's horizon), one line per window.
std::string holdout_section(const std::string& dir, const FitResult& r) {
  static const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  AtomicFile f(dir + "/holdout.csv");
  f.write("window,t0_s,t_s,mean_error_m,spread_error_m,object_error_m,object_angle_error_rad\n");
  std::vector<Series> mean, spread, object;
  double span = 0;
  for (const auto& c : r.holdout) span += c.t_s.empty() ? 0 : c.t_s.back();
  std::string h = fmt::format(
      "<h2>Held-out windows: the calibration's prediction of data the fit did not use</h2>\n<p>The last {:.1f} s "
      "of the recording were left out of the fit. Each window is replayed from its recorded first frame under its "
      "recorded lights with the fitted parameters and no heading noise, as <code>globalswarm fit-check</code> "
      "does.</p>\n<ul>",
      span);
  for (std::size_t w = 0; w < r.holdout.size(); ++w) {
    const auto& c = r.holdout[w];
    for (std::size_t k = 0; k < c.t_s.size(); ++k)
      fmt::print(f.stream(), "{},{},{},{},{},{},{}\n", w, num(r.holdout_t0_s[w]), num(c.t_s[k]), num(c.mean_error_m[k]),
                 num(c.spread_error_m[k]), k < c.object_error_m.size() ? num(c.object_error_m[k]) : "",
                 k < c.object_angle_error_rad.size() ? num(c.object_angle_error_rad[k]) : "");
    const char* col = kColours[w % 6];
    mean.push_back({c.t_s, c.mean_error_m, col});
    spread.push_back({c.t_s, c.spread_error_m, col});
    if (!c.object_error_m.empty()) object.push_back({c.t_s, c.object_error_m, col});
    h += fmt::format("<li>from {:.1f} s: {}</li>\n", r.holdout_t0_s[w], html_escape(check_summary(c)));
  }
  f.commit();
  h += "</ul>\n";
  h += svg_plot(mean, "swarm mean: |simulated - recorded|, per window", "time since the window's start (s)",
                "error (m)");
  h += svg_plot(spread, "swarm spread: simulated - recorded", "time since the window's start (s)", "error (m)");
  if (!object.empty())
    h += svg_plot(object, "object position: |simulated - recorded|", "time since the window's start (s)", "error (m)");
  return h;
}

void write_report(const std::string& dir, const FitResult& r, const std::string& recording_name) {
  make_dirs(dir);
  const auto& c = r.calibration;
  {
    AtomicFile f(dir + "/segments.csv");
    f.write("segment,id,t_change_s,mask_before,mask_after,t_s,x_m,y_m,model_x_m,model_y_m\n");
    for (std::size_t i = 0; i < r.segments.size(); ++i) {
      const auto& s = r.segments[i];
      for (std::size_t k = 0; k < s.t_s.size(); ++k)
        fmt::print(f.stream(), "{},{},{},{},{},{},{},{},{},{}\n", i, s.id, num(s.t_change_s), s.mask_before,
                   s.mask_after, num(s.t_s[k]), num(s.x_m[k]), num(s.y_m[k]), num(s.model_x_m[k]), num(s.model_y_m[k]));
    }
    f.commit();
  }
  {
    AtomicFile f(dir + "/residuals.csv");
    f.write("stage,residual_m\n");
    for (double v : r.residuals_m) fmt::print(f.stream(), "robot,{}\n", num(v));
    for (double v : r.object_residuals_m) fmt::print(f.stream(), "object,{}\n", num(v));
    f.commit();
  }
  if (!r.object_t_s.empty()) {
    AtomicFile f(dir + "/object.csv");
    f.write("t_s,recorded_dx_m,recorded_dy_m,simulated_dx_m,simulated_dy_m\n");
    for (std::size_t k = 0; k < r.object_t_s.size(); ++k)
      fmt::print(f.stream(), "{},{},{},{},{}\n", num(r.object_t_s[k]), num(r.object_x_m[k]), num(r.object_y_m[k]),
                 num(r.sim_x_m[k]), num(r.sim_y_m[k]));
    f.commit();
  }
  const auto& rp = r.replay;
  if (!rp.t_s.empty()) {
    AtomicFile f(dir + "/replay.csv");
    f.write("t_s,id,recorded_x_m,recorded_y_m,simulated_x_m,simulated_y_m\n");
    for (std::size_t k = 0; k < rp.t_s.size(); ++k)
      for (std::size_t i = 0; i < rp.ids.size(); ++i)
        fmt::print(f.stream(), "{},{},{},{},{},{}\n", num(rp.t_s[k]), rp.ids[i], num(rp.rec_x_m[i][k]),
                   num(rp.rec_y_m[i][k]), num(rp.sim_x_m[i][k]), num(rp.sim_y_m[i][k]));
    f.commit();
  }
  auto value = [](const CalibratedValue& v, const char* unit) {
    if (!v.value) return fmt::format("<i>{}</i>", v.status);
    return fmt::format("{:.5g} &plusmn; {:.2g} {}", *v.value, v.sd.value_or(NAN), unit);
  };
  std::string h =
      "<!doctype html><html><head><meta charset='utf-8'><title>globalswarm fit</title>"
      "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}svg{margin:4px}"
      "td,th{padding:2px 10px;text-align:left}</style></head><body>\n";
  h += fmt::format("<h1>Calibration of {}</h1>\n<table>", html_escape(recording_name));
  h += fmt::format("<tr><th>speed</th><td>{}</td></tr>", value(c.speed_mps, "m/s"));
  h += fmt::format("<tr><th>response time</th><td>{}</td></tr>", value(c.response_time_s, "s"));
  if (c.has_object)
    h += fmt::format("<tr><th>object ground friction</th><td>{}</td></tr>", value(c.ground_friction, ""));
  h += fmt::format(
      "<tr><th>stage 1</th><td>{} samples in {} free-motion segments, residual RMS {:.3g} mm, data span "
      "{:.1f} s</td></tr>",
      c.samples, c.segments, 1e3 * c.residual_rms_m, c.time_span_s);
  if (c.has_object)
    h += fmt::format("<tr><th>stage 2</th><td>{} object samples, residual RMS {:.3g} mm</td></tr>", c.object_samples,
                     1e3 * c.object_residual_rms_m);
  h += "</table>\n";
  for (const auto& m : r.messages) h += fmt::format("<p style='color:#b00'>{}</p>\n", html_escape(m));
  h += "<h2>Free-motion segments: recorded (dots) and fitted model (lines)</h2>\n";
  const std::size_t n_show = std::min<std::size_t>(6, r.segments.size());
  for (std::size_t i = 0; i < n_show; ++i) {
    const auto& s = r.segments[i * (r.segments.size() / std::max<std::size_t>(1, n_show))];
    h += svg_plot(
        {{s.x_m, s.y_m, "#d62728", true}, {s.model_x_m, s.model_y_m, "#1f77b4"}},
        fmt::format("robot {} at the change at {:.1f} s ({} to {})", s.id, s.t_change_s, s.mask_before, s.mask_after),
        "x (m)", "y (m)", true);
  }
  h += "<h2>Residuals</h2>\n" + histogram(r.residuals_m, "stage 1: robot position residuals (x and y)");
  if (!r.object_t_s.empty()) {
    h += histogram(r.object_residuals_m, "stage 2: object displacement residuals");
    h += "<h2>Pushing windows: recorded (dots) and replayed (lines) object displacement</h2>\n";
    h += svg_plot({{r.object_t_s, r.object_x_m, "#d62728", true}, {r.object_t_s, r.sim_x_m, "#1f77b4", true}},
                  "object x displacement since each window's settle time", "t (s)", "dx (m)");
    h += svg_plot({{r.object_t_s, r.object_y_m, "#d62728", true}, {r.object_t_s, r.sim_y_m, "#1f77b4", true}},
                  "object y displacement", "t (s)", "dy (m)");
  }
  if (!rp.t_s.empty()) {
    h += fmt::format(
        "<h2>Replay of the recording: recorded (dots) and simulated (lines) trajectories</h2>\n<p>The "
        "recorded light sequence from the recorded start positions of {} robots, {:.1f} s, with the fitted "
        "parameters and no heading noise.{}</p>\n",
        rp.ids.size(), rp.t_s.back() - rp.t_s.front(),
        rp.error.empty() ? std::string() : " It stopped early: " + rp.error);
    static const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                     "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
    std::vector<Series> ss;
    const std::size_t n_show = std::min<std::size_t>(8, rp.ids.size());
    for (std::size_t j = 0; j < n_show; ++j) {
      const std::size_t i = j * (rp.ids.size() / n_show);
      ss.push_back({rp.rec_x_m[i], rp.rec_y_m[i], kColours[j], true});
      ss.push_back({rp.sim_x_m[i], rp.sim_y_m[i], kColours[j], false});
    }
    h += svg_plot(ss, fmt::format("{} of {} robots on the table", n_show, rp.ids.size()), "x (m)", "y (m)", true);
    h += svg_plot({{rp.t_s, rp.rms_m, "#1f77b4"}}, "RMS distance simulated - recorded, over the robots", "t (s)",
                  "RMS (m)");
  }
  if (!r.holdout.empty()) h += holdout_section(dir, r);
  h += "<p>Data: segments.csv, residuals.csv, object.csv, replay.csv";
  h += r.holdout.empty() ? "" : ", holdout.csv";
  h += " in this folder.</p></body></html>\n";
  write_file_atomic(dir + "/index.html", h);
}

void write_check_report(const std::string& dir, const PredictionCheck& c, const std::string& recording_name) {
  make_dirs(dir);
  std::string csv = "t_s,mean_error_m,spread_error_m,object_error_m,object_angle_error_rad\n";
  for (std::size_t k = 0; k < c.t_s.size(); ++k)
    csv += fmt::format("{},{},{},{},{}\n", c.t_s[k], c.mean_error_m[k], c.spread_error_m[k],
                       k < c.object_error_m.size() ? num(c.object_error_m[k]) : "",
                       k < c.object_angle_error_rad.size() ? num(c.object_angle_error_rad[k]) : "");
  write_file_atomic(dir + "/check.csv", csv);
  std::string h = "<!doctype html><html><head><meta charset='utf-8'><title>fit-check " + html_escape(recording_name) +
                  "</title><style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}svg{margin:4px}"
                  "</style></head><body><h1>Predictive check: " +
                  html_escape(recording_name) +
                  "</h1><p>The calibrated simulator from the recording's first frame under its recorded lights, "
                  "no heading noise, against the recording.</p>";
  h += svg_plot({{c.t_s, c.mean_error_m, "#1f77b4"}}, "swarm mean: |simulated - recorded|", "t (s)", "error (m)");
  h += svg_plot({{c.t_s, c.spread_error_m, "#ff7f0e"}}, "swarm spread: simulated - recorded", "t (s)", "error (m)");
  if (!c.object_error_m.empty())
    h += svg_plot({{c.t_s, c.object_error_m, "#d62728"}}, "object position: |simulated - recorded|", "t (s)",
                  "error (m)");
  h += "<table><tr><th>horizon (s)</th><th>largest mean error (m)</th></tr>";
  for (std::size_t i = 0; i < c.horizons_s.size(); ++i)
    h += fmt::format("<tr><td>{}</td><td>{:.4f}</td></tr>", c.horizons_s[i], c.max_mean_error_m[i]);
  h += "</table></body></html>\n";
  write_file_atomic(dir + "/index.html", h);
}

}  // namespace gs::fit
