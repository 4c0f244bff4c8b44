// SPDX-License-Identifier: MIT
#include "reports/report.h"

#include <box2d/box2d.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/version.h"
#include "reports/claims.h"
#include "reports/figure_run.h"
#include "reports/sheet_figure.h"
#include "render/image/image.h"
#include "render/live_frames.h"
#include "render/png_pool.h"
#include "render/renderer.h"
#include "render/run_reader.h"
#include "render/video.h"

namespace gs::reports {

namespace fs = std::filesystem;

namespace {

/// Every built-in figure definition, in the page's order: section "paper" first, then
/// "beyond"; within a section by order, then name.
std::vector<FigureSpec> page_specs() {
  std::vector<FigureSpec> specs;
  for (const BuiltinFigure& b : builtin_figures()) specs.push_back(load_figure_spec(b.name));
  std::stable_sort(specs.begin(), specs.end(), [](const FigureSpec& a, const FigureSpec& b) {
    const bool pa = a.section == "paper", pb = b.section == "paper";
    if (pa != pb) return pa;
    if (a.order != b.order) return a.order < b.order;
    return a.name < b.name;
  });
  return specs;
}

/// Runs a fixed command and returns its first output line ("" when it fails).
std::string first_line_of(const char* command) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command, "r"), pclose);
  if (!p) return "";
  char buf[512];
  if (!fgets(buf, sizeof buf, p.get())) return "";
  std::string s(buf);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string rel(const std::string& path, const std::string& root) {
  return fs::path(path).lexically_relative(root).generic_string();
}

struct GlOutputs {
  std::vector<std::string> files, notes;
  std::string gl_renderer;
  std::set<std::string> sheets_made, videos_made;
};

/// A contact-sheet definition and the run folder of each of its [[run]]s.
struct PageSheet {
  const FigureSpec* spec;
  std::vector<std::string> run_dirs;  ///< parallel to spec->runs
};

GlOutputs render_gl_outputs(const ReportOptions& o, const std::vector<ClaimRun>& runs,
                            const std::vector<PageSheet>& sheets) {
  GlOutputs out;
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>(render::RendererOptions{});
    out.gl_renderer = renderer->description();
  } catch (const Error& e) {
    std::string names;
    for (const PageSheet& s : sheets) names += (names.empty() ? "" : ", ") + s.spec->name;
    out.notes.push_back(fmt::format(
        "Contact sheets ({}) and videos were skipped: no OpenGL context could be made ({}).", names, e.what()));
    return out;
  }
  const std::string runs_dir = o.out_dir + "/runs", fig_dir = o.out_dir + "/figures", vid_dir = o.out_dir + "/videos";
  std::map<std::string, render::RunData> loaded;  // by folder
  auto load = [&](const std::string& dir) -> const render::RunData& {
    auto it = loaded.find(dir);
    if (it == loaded.end()) it = loaded.emplace(dir, render::load_run(dir)).first;
    return it->second;
  };
  auto run = [&](const std::string& name) -> const render::RunData& { return load(runs_dir + "/" + name); };

  // ---- contact sheets: the kind = "sheet" definitions ----
  for (const PageSheet& s : sheets) {
    std::vector<const render::RunData*> rows;
    for (const SheetRowSpec& row : s.spec->sheet.rows)
      for (std::size_t i = 0; i < s.spec->runs.size(); ++i)
        if (s.spec->runs[i].id == row.run) rows.push_back(&load(s.run_dirs[i]));
    out.files.push_back(write_sheet_png(render_sheet(*s.spec, rows, *renderer), fig_dir, s.spec->name));
    out.sheets_made.insert(s.spec->name);
  }

  // ---- videos: one per task ----
  const double video_s = o.quick ? 8.0 : 45.0;
  std::vector<std::pair<std::string, std::vector<std::size_t>>> plan;
  long total = 0;
  for (const ClaimRun& c : runs) {
    if (!c.video) continue;
    const render::RunData& d = run(c.name);
    std::vector<std::size_t> picks;
    for (std::size_t i = 0; i < d.snapshots.size(); ++i)
      if (d.snapshots[i].t_s <= video_s + 1e-9) picks.push_back(i);
    total += static_cast<long>(picks.size());
    plan.emplace_back(c.name, std::move(picks));
  }
  if (first_line_of("ffmpeg -hide_banner -version 2>/dev/null").empty()) {
    out.notes.push_back("Videos were skipped: the ffmpeg command is not available.");
    return out;
  }
  make_dirs(vid_dir);
  Progress progress("video frames", total, o.quiet);
  long done = 0;
  for (const auto& [name, picks] : plan) {
    const render::RunData& d = run(name);
    const std::string frames = vid_dir + "/.frames-" + name;
    make_dirs(frames);
    render::ViewSettings view;
    view.width_px = 640;
    view.height_px = 360;
    {
      render::PngWriterPool pool(0, 1);
      render::ReplayCursor cursor(d);
      long n = 0;
      for (std::size_t i : picks) {
        pool.submit(frames + "/" + render::frame_file_name(n++), renderer->render(cursor.scene(i), view));
        progress.update(++done);
      }
      pool.finish();
    }
    render::VideoOptions vo;
    // Twice real time: the snapshots' simulated spacing, halved.
    const double dt = picks.size() >= 2 ? (d.snapshots[picks.back()].t_s - d.snapshots[picks.front()].t_s) /
                                              static_cast<double>(picks.size() - 1)
                                        : 0.1;
    vo.fps = std::clamp(2.0 / dt, 1.0, 60.0);
    vo.crf = 28;
    const std::string path = vid_dir + "/" + name + ".mp4";
    render::encode_video(frames, static_cast<long>(picks.size()), path, vo);
    fs::remove_all(frames);
    out.files.push_back(path);
    out.videos_made.insert(name);
  }
  progress.finish();
  return out;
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

const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
figure{margin:1.5em 0;border-top:1px solid #ccc;padding-top:1em}img{max-width:100%;height:auto}
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #bbb;padding:0.3em 0.5em;vertical-align:top;text-align:left}
th{background:#eee}.agree,.within{background:#d8f5d0}.disagree,.outside{background:#f8d4d0}
pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:0.85em}.note{background:#fff4c0;padding:0.5em}
video{max-width:100%})";

}  // namespace

std::vector<std::string> report_figure_names() {
  std::vector<std::string> v;
  for (const FigureSpec& s : page_specs()) v.push_back(s.name);
  return v;
}

std::string html_escape(const std::string& text) {
  std::string o;
  o.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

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

ReportResult write_report(const ReportOptions& o) {
  if (o.out_dir.empty()) throw Error("report: --out is empty");
  const auto t0 = std::chrono::steady_clock::now();
  const std::string root = o.out_dir, fig_dir = root + "/figures", runs_dir = root + "/runs";
  make_dirs(fig_dir);
  make_dirs(runs_dir);

  // ---- every simulation in one pool: figure runs in memory, claim runs to DIR/runs ----
  const std::vector<FigureSpec> specs = page_specs();
  ClaimOptions co;
  co.quick = o.quick;
  const std::vector<ClaimRun> claim_list = claim_runs(co);
  std::vector<FigureJob> jobs;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind != FigureKind::plot) continue;
    for (FigureJob& j : figure_jobs(specs[i], o.quick)) {
      j.run_id = fmt::format("f{}/{}", i, j.run_id);
      jobs.push_back(std::move(j));
    }
  }
  for (const ClaimRun& c : claim_list) {
    // Remove what an earlier report left, so that every file is from this run.
    fs::remove_all(runs_dir + "/" + c.name);
    jobs.push_back(FigureJob{"claims/" + c.name, 0, c.scenario, runs_dir + "/" + c.name});
  }
  // The contact sheets' runs: a run that equals a claim run (the same resolved scenario) is
  // drawn from that run's folder; any other is run into DIR/runs/<sheet>-<run id>/.
  std::vector<PageSheet> sheets;
  struct SheetOnlyRun {
    std::string name;
    Scenario scenario;
    std::vector<std::string> overrides;
  };
  std::vector<SheetOnlyRun> sheet_only_runs;  // for the parameters table
  {
    std::map<std::string, std::string> claim_dirs;  // resolved scenario TOML -> folder
    for (const ClaimRun& c : claim_list) claim_dirs.emplace(to_toml(c.scenario), runs_dir + "/" + c.name);
    for (const FigureSpec& spec : specs) {
      if (spec.kind != FigureKind::sheet) continue;
      PageSheet ps{&spec, std::vector<std::string>(spec.runs.size())};
      for (FigureJob& j : figure_jobs(spec, o.quick)) {
        std::size_t i = 0;
        while (spec.runs[i].id != j.run_id) ++i;
        if (auto it = claim_dirs.find(to_toml(j.scenario)); it != claim_dirs.end()) {
          ps.run_dirs[i] = it->second;
          continue;
        }
        const std::string name = fmt::format("{}-{}", spec.name, j.run_id);
        ps.run_dirs[i] = j.out_dir = runs_dir + "/" + name;
        fs::remove_all(j.out_dir);
        claim_dirs.emplace(to_toml(j.scenario), j.out_dir);
        sheet_only_runs.push_back({name, j.scenario, spec.runs[i].overrides});
        j.run_id = "sheets/" + name;
        jobs.push_back(std::move(j));
      }
      sheets.push_back(std::move(ps));
    }
  }
  // Longest first keeps both cores busy to the end.
  std::stable_sort(jobs.begin(), jobs.end(), [](const FigureJob& a, const FigureJob& b) {
    return a.scenario.run.duration_s * a.scenario.robots.count > b.scenario.run.duration_s * b.scenario.robots.count;
  });
  FigureRunOptions fo;
  fo.quick = o.quick;
  fo.jobs = o.jobs;
  fo.quiet = o.quiet;
  ReportResult result;
  auto lap = [&, last = t0](const char* stage) mutable {
    const auto now = std::chrono::steady_clock::now();
    result.stages_s.emplace_back(stage, std::chrono::duration<double>(now - last).count());
    last = now;
  };
  RunTables tables = run_figure_jobs(jobs, fo);
  lap("simulations");
  std::vector<RunTables> per(specs.size());
  for (auto& [key, v] : tables) {
    if (key.rfind("f", 0) != 0) continue;
    const std::size_t slash = key.find('/');
    per[std::stoul(key.substr(1, slash - 1))][key.substr(slash + 1)] = std::move(v);
  }
  tables.clear();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind != FigureKind::plot) continue;
    plot::Figure fig = build_figure(specs[i], per[i]);
    plot::validate(fig);
    for (std::string& p : write_figure_files(fig, fig_dir, specs[i].name)) result.files.push_back(rel(p, root));
  }
  per.clear();
  lap("figures");

  // ---- claims, from the written runs ----
  const nlohmann::json claims = compute_claims(runs_dir, co);
  write_file_atomic(root + "/claims.json", claims.dump(2) + "\n");
  result.files.push_back("claims.json");
  lap("claims");

  // ---- contact sheets and videos ----
  GlOutputs gl = render_gl_outputs(o, claim_list, sheets);
  for (const auto& f : gl.files) result.files.push_back(rel(f, root));
  result.notes = gl.notes;
  lap("sheets and videos");

  // ---- the page ----
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string h;
  auto add = [&](const std::string& s) { h += s; };
  add("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>globalswarm: figure "
      "report</title>\n<style>");
  add(kStyle);
  add("</style></head><body>\n<h1>globalswarm: the figures of Shahrokhi &amp; Becker (CASE 2016) from fresh "
      "simulations</h1>\n");
  std::string stages;
  for (const auto& [name, sec] : result.stages_s)
    stages += fmt::format("{}{} {:.1f} s", stages.empty() ? "" : ", ", name, sec);
  add(fmt::format(
      "<p>globalswarm {}{}. {} simulations ({} jobs in parallel) and the pictures took {:.0f} s of wall time ({}). "
      "Time axes are simulated seconds (the paper's are the browser's wall clock, about 3.3–3.9 × simulated "
      "time).</p>\n",
      html_escape(kVersion),
      o.quick ? ", <b>quick mode</b> (fewer seeds, shorter runs and videos: numbers differ from a full report)" : "",
      jobs.size(), o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), wall_s,
      stages));
  for (const auto& n : result.notes) add("<p class=\"note\">" + html_escape(n) + "</p>\n");
  add("<p>Contents: <a href=\"#figures\">figures</a> · <a href=\"#claims\">claims</a> · <a href=\"#videos\">videos</a> "
      "· "
      "<a href=\"#parameters\">parameters and seeds</a> · <a href=\"#discrepancies\">paper, original code and "
      "globalswarm</a> · "
      "<a href=\"#versions\">software</a> · <a href=\"claims.json\">claims.json</a></p>\n");

  add("<h2 id=\"figures\">Figures</h2>\n");
  // Every definition in page order (page_specs()): the paper's figures and contact sheets by
  // figure number, then the ones beyond the paper.
  bool beyond_heading = false;
  for (const FigureSpec& s : specs) {
    if (s.section != "paper" && !beyond_heading) {
      add("<h2 id=\"beyond\">Beyond the paper</h2>\n");
      beyond_heading = true;
    }
    if (s.kind == FigureKind::sheet) {
      if (gl.sheets_made.count(s.name))
        add(
            fmt::format("<figure id=\"{0}\"><img src=\"figures/{0}.png\" alt=\"{1}\"><figcaption><b>{1}</b> {2} Runs: "
                        "<a href=\"runs/\">runs/</a>.</figcaption></figure>\n",
                        s.name, html_escape(s.title), html_escape(s.caption)));
      else
        add(
            fmt::format("<figure id=\"{0}\"><p class=\"note\"><b>{1}</b>: not rendered (no OpenGL context; see the "
                        "note above).</p></figure>\n",
                        s.name, html_escape(s.title)));
      continue;
    }
    add(
        fmt::format("<figure id=\"{0}\"><img src=\"figures/{0}.png\" alt=\"{1}\"><figcaption><b>{1}</b> {2} "
                    "Files: <a href=\"figures/{0}.svg\">SVG</a>, <a href=\"figures/{0}.pdf\">PDF</a>, <a "
                    "href=\"figures/{0}.csv\">CSV</a>.",
                    s.name, html_escape(s.title), html_escape(s.caption)));
    add("<table><tr><th>run</th><th>scenario</th><th>overrides</th><th>seeds</th></tr>");
    for (const RunSpec& r : s.runs)
      add(fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>", html_escape(r.id),
                      html_escape(r.scenario),
                      html_escape(list_overrides(r.overrides)) +
                          (o.quick ? fmt::format(" (quick: at most {} s)", s.quick_duration_s) : ""),
                      html_escape(seeds_text(s, r, o.quick))));
    add("</table></figcaption></figure>\n");
  }

  add("<h2 id=\"claims\">Claims of the paper against the runs</h2>\n<p>Every cell below is computed from the runs "
      "under "
      "<a href=\"runs/\">runs/</a> (their trajectory.csv and summary.json); the same numbers are in <a "
      "href=\"claims.json\">claims.json</a>.</p>\n");
  add("<table><tr><th>claim (paper)</th><th>section</th><th>measured</th><th>verdict</th></tr>\n");
  for (const auto& c : claims["claims"]) {
    std::string runs_cell;
    for (const auto& r : c["runs"]) {
      const std::string n = r.get<std::string>();
      runs_cell += fmt::format(" <a href=\"runs/{0}/summary.json\">{0}</a>", html_escape(n));
    }
    const std::string v = c["verdict"].get<std::string>();
    add(fmt::format("<tr><td>{}</td><td>{}</td><td>{}<br><small>runs:{}</small></td><td class=\"{}\">{}</td></tr>\n",
                    html_escape(c["claim"].get<std::string>()), html_escape(c["section"].get<std::string>()),
                    html_escape(c["measured"].get<std::string>()), runs_cell, v, v));
  }
  add("</table>\n<h3>Against the reference's re-run of the original "
      "code</h3>\n<table><tr><th>quantity</th><th>original</th><th>band [min, "
      "max]</th><th>measured</th><th>verdict</th><th>source</th></tr>\n");
  for (const auto& r : claims["reference"]) {
    const std::string v = r["verdict"].get<std::string>();
    add(fmt::format(
        "<tr><td>{}</td><td>{:.2f}</td><td>[{:.2f}, {:.2f}]<br><small>{}</small></td><td>{:.2f}<br><small><a "
        "href=\"runs/{}/trajectory.csv\">run</a></small></td><td class=\"{}\">{}</td><td>{}</td></tr>\n",
        html_escape(r["quantity"].get<std::string>()), r["original"].get<double>(), r["original_min"].get<double>(),
        r["original_max"].get<double>(), html_escape(r["band"].get<std::string>()), r["measured"].get<double>(),
        html_escape(r["run"].get<std::string>()), v, v, html_escape(r["source"].get<std::string>())));
  }
  add("</table>\n");

  add("<h2 id=\"videos\">Videos</h2>\n");
  if (gl.videos_made.empty()) add("<p class=\"note\">No videos: see the note at the top.</p>\n");
  for (const ClaimRun& c : claim_list)
    if (gl.videos_made.count(c.name))
      add(fmt::format(
          "<figure><video controls preload=\"none\" width=\"640\" height=\"360\" src=\"videos/{0}.mp4\"></video>"
          "<figcaption>{1} (first {2:.0f} s simulated, twice real time): <a "
          "href=\"videos/{0}.mp4\">videos/{0}.mp4</a></figcaption></figure>\n",
          c.name, html_escape(c.summary), o.quick ? 8.0 : 45.0));

  add("<h2 id=\"parameters\">Parameters and seeds</h2>\n<p>The runs of the claims, sheets and videos (each folder "
      "holds the fully resolved "
      "scenario.toml, which <code>globalswarm run DIR/scenario.toml</code> reproduces). The figures' runs are listed "
      "under each figure: "
      "a preset with the overrides "
      "shown.</p>\n<table><tr><th>run</th><th>scenario</th><th>overrides</th><th>seed</th><th>duration "
      "(s)</th><th>files</th></tr>\n");
  for (const ClaimRun& c : claim_list)
    add(
        fmt::format("<tr><td>{0}</td><td>{1}</td><td>{2}</td><td>{3}</td><td>{4:g}</td><td><a "
                    "href=\"runs/{0}/scenario.toml\">scenario.toml</a>, "
                    "<a href=\"runs/{0}/summary.json\">summary.json</a>, <a "
                    "href=\"runs/{0}/trajectory.csv\">trajectory.csv</a></td></tr>\n",
                    html_escape(c.name), html_escape(c.scenario.name), html_escape(list_overrides(c.overrides)),
                    c.scenario.run.seed, c.scenario.run.duration_s));
  for (const SheetOnlyRun& r : sheet_only_runs)
    add(
        fmt::format("<tr><td>{0}</td><td>{1}</td><td>{2}</td><td>{3}</td><td>{4:g}</td><td><a "
                    "href=\"runs/{0}/scenario.toml\">scenario.toml</a>, "
                    "<a href=\"runs/{0}/summary.json\">summary.json</a>, <a "
                    "href=\"runs/{0}/trajectory.csv\">trajectory.csv</a></td></tr>\n",
                    html_escape(r.name), html_escape(r.scenario.name), html_escape(list_overrides(r.overrides)),
                    r.scenario.run.seed, r.scenario.run.duration_s));
  add("</table>\n<h3>Resolved presets</h3>\n");
  {
    // Every built-in scenario a run on this page starts from.
    std::set<std::string> used;
    for (const ClaimRun& c : claim_list) used.insert(c.scenario.name);
    for (const FigureSpec& s : specs)
      for (const RunSpec& r : s.runs) used.insert(r.scenario);
    for (const BuiltinScenario& b : builtin_scenarios())
      if (used.count(b.name))
        add(fmt::format("<details><summary>{}</summary><pre>{}</pre></details>\n", b.name,
                        html_escape(to_toml(load_scenario(b.name)))));
  }

  add("<h2 id=\"discrepancies\">Paper, original code and globalswarm</h2>\n<p>From the reference on the original "
      "simulations (§6) and "
      "globalswarm's README.</p>\n<table><tr><th>#</th><th>topic</th><th>paper</th><th>original "
      "code</th><th>globalswarm</th></tr>\n");
  {
    toml::table t;
    try {
      t = toml::parse(std::string_view(discrepancies_toml()), std::string_view("reports/discrepancies.toml"));
    } catch (const toml::parse_error& e) {
      throw Error(fmt::format("reports/discrepancies.toml:{}: {}", e.source().begin.line, e.description()));
    }
    int n = 0;
    if (const toml::array* rows = t["discrepancy"].as_array())
      for (const auto& row : *rows) {
        const toml::table* r = row.as_table();
        if (!r) continue;
        auto f = [&](const char* k) { return html_escape((*r)[k].value_or(std::string("?"))); };
        add(fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", ++n, f("topic"),
                        f("paper"), f("original"), f("globalswarm")));
      }
  }
  add("</table>\n");

  const std::string ffmpeg = first_line_of("ffmpeg -hide_banner -version 2>/dev/null");
  add("<h2 id=\"versions\">Software</h2>\n<table>\n");
  add(fmt::format("<tr><th>globalswarm</th><td>{}</td></tr>\n", html_escape(kVersion)));
  add(fmt::format("<tr><th>Box2D</th><td>{}.{}.{}</td></tr>\n", b2_version.major, b2_version.minor,
                  b2_version.revision));
  add(fmt::format("<tr><th>GL_RENDERER</th><td>{}</td></tr>\n",
                  html_escape(gl.gl_renderer.empty() ? "(no context)" : gl.gl_renderer)));
  add(fmt::format("<tr><th>cairo</th><td>{}</td></tr>\n", html_escape(cairo_version_string())));
  add(fmt::format("<tr><th>ffmpeg</th><td>{}</td></tr>\n", html_escape(ffmpeg.empty() ? "(not found)" : ffmpeg)));
  add(fmt::format("<tr><th>threads</th><td>{}</td></tr>\n",
                  o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
  add("</table>\n</body></html>\n");
  result.index_html = root + "/index.html";
  write_file_atomic(result.index_html, h);
  result.files.push_back("index.html");
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gs::reports
