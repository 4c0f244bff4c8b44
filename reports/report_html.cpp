// SPDX-License-Identifier: MIT
#include "reports/report_html.h"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <thread>

#include "core/engine_info.h"
#include "core/html.h"
#include "core/outcome.h"
#include "core/version.h"
#include "reports/discrepancies.h"

namespace gs::reports {

std::vector<std::string> html_references(const std::string& html) {
  std::vector<std::string> refs;
  for (const std::string key : {"src=\"", "href=\""}) {
    for (std::size_t p = html.find(key); p != std::string::npos; p = html.find(key, p + 1)) {
      // Only attributes: the key must follow whitespace (not e.g. "data-src=").
      if (p == 0 || !std::isspace(static_cast<unsigned char>(html[p - 1]))) continue;
      const std::size_t a = p + key.size(), b = html.find('"', a);
      if (b == std::string::npos) break;
      refs.push_back(html.substr(a, b - a));
    }
  }
  return refs;
}

namespace detail {

namespace {

const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
figure{margin:1.5em 0;border-top:1px solid #ccc;padding-top:1em}img{max-width:100%;height:auto}
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #bbb;padding:0.3em 0.5em;vertical-align:top;text-align:left}
th{background:#eee}.agree,.within{background:#d8f5d0}.disagree,.outside{background:#f8d4d0}.inconclusive{background:#f3ecc8}
pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:0.85em}.note{background:#fff4c0;padding:0.5em}
video{max-width:100%})";

int threads(const ReportOptions& o) {
  return o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string list_overrides(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

std::string seeds_text(const FigureSpec& spec, const RunSpec& run, bool quick) {
  std::vector<unsigned long long> seeds = run.seeds;
  if (seeds.empty()) return std::to_string(load_scenario(run.scenario, run.overrides).run.seed) + " (the scenario's)";
  if (quick && seeds.size() > static_cast<std::size_t>(spec.quick_seeds))
    seeds.resize(static_cast<std::size_t>(spec.quick_seeds));
  std::string s;
  for (auto x : seeds) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

/// The head, the title, the timings, the notes and the contents line.
std::string page_header(const ReportPage& p) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>globalswarm: figure "
      "report</title>\n<style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>globalswarm: the figures of Shahrokhi &amp; Becker (CASE 2016) from fresh "
       "simulations</h1>\n";
  std::string stages;
  for (const auto& [name, sec] : p.stages_s)
    stages += fmt::format("{}{} {:.1f} s", stages.empty() ? "" : ", ", name, sec);
  h += fmt::format(
      "<p>globalswarm {}{}. {} simulations ({} jobs in parallel) and the pictures took {:.0f} s of wall time ({}). "
      "Time axes are simulated seconds (the paper's are the browser's wall clock, about 3.3–3.9 × simulated "
      "time).</p>\n",
      html_escape(kVersion),
      p.options.quick ? ", <b>quick mode</b> (fewer seeds, shorter runs and videos: numbers differ from a full report)"
                      : "",
      p.simulations, threads(p.options), p.wall_s, stages);
  for (const auto& n : p.media.notes) h += "<p class=\"note\">" + html_escape(n) + "</p>\n";
  h += "<p>Contents: <a href=\"#figures\">figures</a> · <a href=\"#claims\">claims</a> · <a "
       "href=\"#pose-benchmark\">pose benchmark</a> · <a href=\"#videos\">videos</a> "
       "· <a href=\"#parameters\">parameters and seeds</a> · <a href=\"#discrepancies\">paper, original code and "
       "globalswarm</a> · <a href=\"#versions\">software</a> · <a href=\"claims.json\">claims.json</a></p>\n";
  return h;
}

/// A contact sheet: its image, or a note when it could not be drawn.
std::string sheet_figure(const FigureSpec& s, bool made) {
  if (made)
    return fmt::format(
        "<figure id=\"{0}\"><img src=\"figures/{0}.png\" alt=\"{1}\"><figcaption><b>{1}</b> {2} Runs: "
        "<a href=\"runs/\">runs/</a>.</figcaption></figure>\n",
        s.name, html_escape(s.title), html_escape(s.caption));
  return fmt::format(
      "<figure id=\"{0}\"><p class=\"note\"><b>{1}</b>: not rendered (no OpenGL context; see the "
      "note above).</p></figure>\n",
      s.name, html_escape(s.title));
}

/// A plot: its image, its files and its runs.
std::string plot_figure(const FigureSpec& s, bool quick) {
  std::string h = fmt::format(
      "<figure id=\"{0}\"><img src=\"figures/{0}.png\" alt=\"{1}\"><figcaption><b>{1}</b> {2} "
      "Files: <a href=\"figures/{0}.svg\">SVG</a>, <a href=\"figures/{0}.pdf\">PDF</a>, <a "
      "href=\"figures/{0}.csv\">CSV</a>.",
      s.name, html_escape(s.title), html_escape(s.caption));
  h += "<table><tr><th>run</th><th>scenario</th><th>overrides</th><th>seeds</th></tr>";
  for (const RunSpec& r : s.runs)
    h +=
        fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>", html_escape(r.id), html_escape(r.scenario),
                    html_escape(list_overrides(r.overrides)) +
                        (quick ? fmt::format(" (quick: at most {} s)", s.quick_duration_s) : ""),
                    html_escape(seeds_text(s, r, quick)));
  h += "</table></figcaption></figure>\n";
  return h;
}

/// Every definition in page order: the paper's figures and contact sheets by figure number, then
/// the ones beyond the paper under their own heading.
std::string figures_section(const ReportPage& p) {
  std::string h = "<h2 id=\"figures\">Figures</h2>\n";
  bool beyond_heading = false;
  for (const FigureSpec& s : p.specs) {
    if (s.section != "paper" && !beyond_heading) {
      h += "<h2 id=\"beyond\">Beyond the paper</h2>\n";
      beyond_heading = true;
    }
    h += s.kind == FigureKind::sheet ? sheet_figure(s, p.media.sheets_made.count(s.name) > 0)
                                     : plot_figure(s, p.options.quick);
  }
  return h;
}

/// The door at its pushing points and the C sweep as a band, with the optimum's interval.
std::string door_section(const nlohmann::json& claims) {
  const nlohmann::json& door = claims["door"];
  const nlohmann::json& sw = door["sweep"];
  const double level = claims["statistics"]["level"].get<double>();
  std::string h = fmt::format(
      "<h3 id=\"door\">The door: turning rate by pushing point</h3>\n<p>Turning rate of the door (least-squares slope "
      "of its angle over {}–{} s, °/s) with Brownian noise {} N, {} seeds per C: mean and {:.0f} % t interval. The "
      "paper's Fig. 2 ranks 5L/8 first; its curve labelled \"C = L/2\" was run by the original code at C ≈ 7L/12, "
      "and the original code re-run in simulated time turns the door fastest at the true L/2.</p>\n<table><tr><th>C"
      "</th><th>turning rate (°/s)</th><th>robots engaged</th><th>n</th></tr>\n",
      door["rate_window_s"][0].get<double>(), door["rate_window_s"][1].get<double>(),
      door["brownian_force_N"].get<double>(), sw["n"].get<int>(), 100 * level);
  for (const auto& p : door["points"])
    h += fmt::format(
        "<tr><td>{} ({:.3f} L)</td><td>{:.2f} [{:.2f}, {:.2f}]</td><td>{:.1f} [{:.1f}, {:.1f}]</td><td>{}</td></tr>\n",
        html_escape(p["label"].get<std::string>()), p["c"].get<double>(), p["rate_deg_per_s"]["mean"].get<double>(),
        p["rate_deg_per_s"]["lo"].get<double>(), p["rate_deg_per_s"]["hi"].get<double>(),
        p["engaged"]["mean"].get<double>(), p["engaged"]["lo"].get<double>(), p["engaged"]["hi"].get<double>(),
        p["rate_deg_per_s"]["n"].get<int>());
  h += fmt::format(
      "</table>\n<figure id=\"door_c_band\"><img src=\"figures/door_c_band.png\" alt=\"the C "
      "sweep\"><figcaption><b>The C "
      "sweep.</b> Mean turning rate over {} seeds at each C (line) with its {:.0f} % t interval (band). Optimum (the "
      "largest mean): C = {:.3f} L; {:.0f} % bootstrap interval of the optimum: [{:.3f} L, {:.3f} L] ({} resamples "
      "of each C's seeds, seed {}). Files: <a href=\"figures/door_c_band.svg\">SVG</a>, <a "
      "href=\"figures/door_c_band.pdf\">PDF</a>, <a href=\"figures/door_c_band.csv\">CSV</a>.</figcaption></figure>\n",
      sw["n"].get<int>(), 100 * level, sw["optimum_c"].get<double>(), 100 * level, sw["optimum_lo"].get<double>(),
      sw["optimum_hi"].get<double>(), sw["resamples"].get<long>(), sw["bootstrap_seed"].get<unsigned long long>());
  return h;
}

/// The claims table (the method and each verdict rule before the numbers), the door's section,
/// then the comparison with the original simulations.
std::string claims_section(const nlohmann::json& claims) {
  const nlohmann::json& stat = claims["statistics"];
  std::string h = fmt::format(
      "<h2 id=\"claims\">Claims of the paper against the runs</h2>\n<p>Every cell below is computed from the runs "
      "under <a href=\"runs/\">runs/</a> (their trajectory.csv and summary.json); the same numbers are in <a "
      "href=\"claims.json\">claims.json</a>. Each claim is measured over {} seeds with noise (Brownian force on "
      "every robot for the force-driven tasks; heading noise and the random start layout on the kilobot rig).</p>\n"
      "<p><b>Statistics.</b> {}</p>\n<p><b>Verdicts.</b> {} Each claim's rule is stated in its row, before the "
      "numbers.</p>\n",
      claims["seeds"].get<int>(), html_escape(stat["method"].get<std::string>()),
      html_escape(stat["verdicts"].get<std::string>()));
  h += "<table><tr><th>claim (paper)</th><th>section</th><th>verdict rule</th><th>measured</th><th>verdict</th></tr>\n";
  for (const auto& c : claims["claims"]) {
    const std::string v = c["verdict"].get<std::string>();
    h += fmt::format(
        "<tr id=\"claim-{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}<br><small>{} runs, e.g. <a "
        "href=\"runs/{}/summary.json\">{}</a></small></td><td class=\"{}\">{}</td></tr>\n",
        html_escape(c["id"].get<std::string>()), html_escape(c["claim"].get<std::string>()),
        html_escape(c["section"].get<std::string>()), html_escape(c["rule"].get<std::string>()),
        html_escape(c["measured"].get<std::string>()), c["runs"].size(), html_escape(c["runs"][0].get<std::string>()),
        html_escape(c["runs"][0].get<std::string>()), v, v);
  }
  h += "</table>\n";
  h += door_section(claims);
  h += "<h3>Against the original simulations, re-run in simulated time</h3>\n<p>Single runs without noise, as "
       "the originals were re-run.</p>\n<table><tr><th>quantity</th>"
       "<th>original</th><th>band [min, max]</th><th>measured</th><th>verdict</th><th>source</th></tr>\n";
  for (const auto& r : claims["reference"]) {
    const std::string v = r["verdict"].get<std::string>();
    h += fmt::format(
        "<tr><td>{}</td><td>{:.2f}</td><td>[{:.2f}, {:.2f}]<br><small>{}</small></td><td>{:.2f}<br><small><a "
        "href=\"runs/{}/trajectory.csv\">run</a></small></td><td class=\"{}\">{}</td><td>{}</td></tr>\n",
        html_escape(r["quantity"].get<std::string>()), r["original"].get<double>(), r["original_min"].get<double>(),
        r["original_max"].get<double>(), html_escape(r["band"].get<std::string>()), r["measured"].get<double>(),
        html_escape(r["run"].get<std::string>()), v, v, html_escape(r["source"].get<std::string>()));
  }
  h += "</table>\n";
  return h;
}

/// "MEDIAN / P90" (and " / MAX") of a spread, or "–" without values.
std::string spread_text(const nlohmann::json& j, int digits, bool with_max) {
  if (j["median"].is_null()) return "–";
  std::string t = fmt::format("{:.{}f} / {:.{}f}", j["median"].get<double>(), digits, j["p90"].get<double>(), digits);
  if (with_max) t += fmt::format(" / {:.{}f}", j["max"].get<double>(), digits);
  return t;
}

/// The pose benchmark: where its runs come from, the rule, the table and the success map.
std::string pose_benchmark_section(const nlohmann::json& pb) {
  const OutcomeTolerances tol;
  std::string h = "<h2 id=\"pose-benchmark\">Pose control over many goals: the pose benchmark</h2>\n<p>";
  if (pb["from_sweeps"].get<bool>()) {
    h += "From finished benchmark sweeps (<code>report --pose-benchmark</code>): ";
    std::string list;
    for (const auto& s : pb["sources"])
      list += fmt::format("{}{} ({}, {} runs of at most {:.0f} s)", list.empty() ? "" : "; ",
                          html_escape(s["controller"].get<std::string>()), html_escape(s["source"].get<std::string>()),
                          s["runs"].get<std::size_t>(), s["duration_s"].get<double>());
    h += list + ".";
  } else {
    const auto& s = pb["sources"][0];
    h += fmt::format(
        "<b>A subset run by this report</b>, not the whole benchmark: the first {} goals of the benchmark's 48 "
        "(core/sweep/examples/pose_benchmark.toml), from the preset's start without noise, with that file's "
        "controller and settings ({}), each run at most {:.0f} s{}, in <a href=\"runs/\">runs/pose_goal_*</a>. The "
        "whole benchmark (its controller over 48 goals × 2 starts × 2 noise levels, and Alg. 2 as printed and Alg. 1 "
        "over the 48 goals) is three sweeps, <code>globalswarm sweep core/sweep/examples/pose_benchmark.toml --out "
        "pb/pose --jobs 2</code>, the same of <code>pose_benchmark_printed.toml</code> into <code>pb/printed</code> "
        "and of <code>pose_benchmark_naive.toml</code> into <code>pb/naive</code>, then <code>globalswarm report "
        "--pose-benchmark pb</code>.",
        s["runs"].get<std::size_t>(), html_escape(s["controller"].get<std::string>()), s["duration_s"].get<double>(),
        pb["quick"].get<bool>() ? " (quick mode: shortened, so that few goals can be held)" : "");
  }
  h += fmt::format(
      "</p>\n<p><b>Rule.</b> A run succeeds when it holds its goal: the object's centre within {} m of the goal on "
      "each world axis and its axis within {:.0f}° of the goal angle, for {:.0f} s without a break (the run stops "
      "then, else at its limit). A run that never holds its goal failed, for the first cause that applies at its "
      "end: <i>wall</i>, the object within {} m of a wall; <i>split</i>, the swarm's variance above the regathering "
      "threshold for more than {:.0f} % of the last {:.0f} s; <i>timeout</i>, anything else (core/outcome.h). "
      "Success: held runs / runs, with its {:.0f} % Wilson interval; time to goal (the start of the hold): median "
      "and 90th percentile (nearest rank) over the held runs; final errors (the larger per-axis position error, and "
      "the angle error): median, 90th percentile and maximum over the runs that finished.</p>\n",
      tol.hold_axis_m, tol.hold_angle_rad * 180 / 3.14159265358979323846, tol.hold_s, tol.wall_clearance_m,
      100 * tol.split_fraction, tol.split_window_s, 100 * pb["level"].get<double>());
  h += "<table><tr><th>controller</th><th>start</th><th>noise (N)</th><th>runs</th><th>held</th><th>success "
       "[Wilson interval]</th><th>time to goal, median / p90 (s)</th><th>final position error, median / p90 / max "
       "(m)</th><th>final angle error, median / p90 / max (°)</th><th>failures: wall / split / timeout</th>"
       "<th>errors</th></tr>\n";
  for (const auto& r : pb["rows"]) {
    const auto& w = r["success"];
    const std::string noise =
        r["noise_N"].is_number() ? fmt::format("{:g}", r["noise_N"].get<double>()) : r["noise_N"].get<std::string>();
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.0f} % [{:.0f} %, {:.0f} %]</td><td>{}"
        "</td><td>{}</td><td>{}</td><td>{} / {} / {}</td><td>{}</td></tr>\n",
        html_escape(r["controller"].get<std::string>()), html_escape(r["start"].get<std::string>()), html_escape(noise),
        r["runs"].get<std::size_t>(), r["held"].get<std::size_t>(), 100 * w["value"].get<double>(),
        100 * w["lo"].get<double>(), 100 * w["hi"].get<double>(), spread_text(r["time_to_goal_s"], 0, false),
        spread_text(r["final_axis_error_m"], 2, true), spread_text(r["final_angle_error_deg"], 1, true),
        r["failures"]["wall"].get<int>(), r["failures"]["split"].get<int>(), r["failures"]["timeout"].get<int>(),
        r["errors"].get<std::size_t>());
  }
  h += "</table>\n<figure id=\"pose_success_map\"><img src=\"figures/pose_success_map.png\" alt=\"the pose "
       "benchmark's success map\"><figcaption><b>The success map.</b> Each goal at its position, with a segment "
       "along its angle: a disc coloured by its time to goal when held, else a marker for the cause of the failure; "
       "the dashed outline is the object at its start. One panel per controller, start pose and noise level. Files: "
       "<a href=\"figures/pose_success_map.svg\">SVG</a>, <a href=\"figures/pose_success_map.pdf\">PDF</a>; the "
       "runs: <a href=\"pose_benchmark_runs.csv\">pose_benchmark_runs.csv</a>, the table: <a "
       "href=\"pose_benchmark.json\">pose_benchmark.json</a>.</figcaption></figure>\n";
  return h;
}

std::string videos_section(const ReportPage& p) {
  std::string h = "<h2 id=\"videos\">Videos</h2>\n";
  if (p.media.videos_made.empty()) h += "<p class=\"note\">No videos: see the note at the top.</p>\n";
  for (const ClaimRun& c : p.claim_runs)
    if (p.media.videos_made.count(c.name))
      h += fmt::format(
          "<figure><video controls preload=\"none\" width=\"640\" height=\"360\" src=\"videos/{0}.mp4\"></video>"
          "<figcaption>{1} (first {2:.0f} s simulated, twice real time): <a "
          "href=\"videos/{0}.mp4\">videos/{0}.mp4</a></figcaption></figure>\n",
          c.name, html_escape(c.summary), video_length_s(p.options.quick));
  return h;
}

/// A run folder's row of the parameters table.
std::string run_row(const std::string& name, const Scenario& scenario, const std::vector<std::string>& overrides) {
  return fmt::format(
      "<tr><td>{0}</td><td>{1}</td><td>{2}</td><td>{3}</td><td>{4:g}</td><td><a "
      "href=\"runs/{0}/scenario.toml\">scenario.toml</a>, <a href=\"runs/{0}/summary.json\">summary.json</a>, <a "
      "href=\"runs/{0}/trajectory.csv\">trajectory.csv</a></td></tr>\n",
      html_escape(name), html_escape(scenario.name), html_escape(list_overrides(overrides)), scenario.run.seed,
      scenario.run.duration_s);
}

/// The run folders of the claims, sheets and videos, then every built-in scenario the page's runs
/// start from, resolved.
std::string parameters_section(const ReportPage& p) {
  std::string h = fmt::format(
      "<h2 id=\"parameters\">Parameters and seeds</h2>\n<p>The runs of the claims, sheets and videos (each folder "
      "holds the fully resolved scenario.toml, which <code>globalswarm run DIR/scenario.toml</code> reproduces). "
      "The figures' runs are listed under each figure: a preset with the overrides shown.</p>\n<details "
      "open><summary>{} "
      "run folders</summary><table><tr><th>run</th>"
      "<th>scenario</th><th>overrides</th><th>seed</th><th>duration (s)</th><th>files</th></tr>\n",
      p.claim_runs.size() + p.sheet_only_runs.size());
  for (const ClaimRun& c : p.claim_runs) h += run_row(c.name, c.scenario, c.overrides);
  for (const SheetOnlyRun& r : p.sheet_only_runs) h += run_row(r.name, r.scenario, r.overrides);
  h += "</table></details>\n<h3>Resolved presets</h3>\n";
  std::set<std::string> used;
  for (const ClaimRun& c : p.claim_runs) used.insert(c.scenario.name);
  for (const FigureSpec& s : p.specs)
    for (const RunSpec& r : s.runs) used.insert(r.scenario);
  for (const BuiltinScenario& b : builtin_scenarios())
    if (used.count(b.name))
      h += fmt::format("<details><summary>{}</summary><pre>{}</pre></details>\n", b.name,
                       html_escape(to_toml(load_scenario(b.name))));
  return h;
}

std::string discrepancies_section() {
  std::string h =
      "<h2 id=\"discrepancies\">Paper, original code and globalswarm</h2>\n<p>Where the paper's text, the authors' "
      "original simulations (the code and the data they plotted) and globalswarm differ "
      "(reports/discrepancies.toml).</p>\n<table><tr><th>#</th><th>topic</th><th>paper</th><th>original "
      "code</th><th>globalswarm</th></tr>\n";
  int n = 0;
  for (const Discrepancy& d : discrepancies())
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", ++n, html_escape(d.topic),
                     html_escape(d.paper), html_escape(d.original), html_escape(d.globalswarm));
  h += "</table>\n";
  return h;
}

std::string software_section(const ReportPage& p) {
  const std::string ffmpeg = ffmpeg_version();
  std::string h = "<h2 id=\"versions\">Software</h2>\n<table>\n";
  h += fmt::format("<tr><th>globalswarm</th><td>{}</td></tr>\n", html_escape(kVersion));
  h += fmt::format("<tr><th>Box2D</th><td>{}</td></tr>\n", html_escape(physics_engine_version()));
  h += fmt::format("<tr><th>GL_RENDERER</th><td>{}</td></tr>\n",
                   html_escape(p.media.gl_renderer.empty() ? "(no context)" : p.media.gl_renderer));
  h += fmt::format("<tr><th>cairo</th><td>{}</td></tr>\n", html_escape(cairo_version_string()));
  h += fmt::format("<tr><th>ffmpeg</th><td>{}</td></tr>\n", html_escape(ffmpeg.empty() ? "(not found)" : ffmpeg));
  h += fmt::format("<tr><th>threads</th><td>{}</td></tr>\n", threads(p.options));
  h += "</table>\n";
  return h;
}

}  // namespace

std::string report_html(const ReportPage& p) {
  return page_header(p) + figures_section(p) + claims_section(p.claims) + pose_benchmark_section(p.pose_benchmark) +
         videos_section(p) + parameters_section(p) + discrepancies_section() + software_section(p) + "</body></html>\n";
}

}  // namespace detail

}  // namespace gs::reports
