// SPDX-License-Identifier: MIT
// Tests of the report on one quick report: made by the ctest fixture reports_report_quick
// (GS_REPORT_DIR), or here when the variable is unset.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/html.h"
#include "reports/claims.h"
#include "reports/discrepancies.h"
#include "reports/figure_def.h"
#include "reports/reference_values.h"
#include "reports/report.h"
#include "render/image/image.h"
#include "tests/capability.h"

namespace fs = std::filesystem;
using gs::reports::compute_claims;

namespace {

// Without an OpenGL context the report leaves out its contact sheets and videos, without the
// ffmpeg command its videos, and says so on the page: accepted on a laptop, a failure under
// GS_REQUIRE_ALL=1 (tests/capability.h).
bool has_sheets(const std::string& html) {
  if (html.find("no OpenGL context could be made") == std::string::npos) return true;
  EXPECT_TRUE(gs::tests::missing_capability_tolerated("gl", "the report has no contact sheets: no OpenGL context"));
  return false;
}

bool has_videos(const std::string& html) {
  if (html.find("ffmpeg command is not available") == std::string::npos) return true;
  EXPECT_TRUE(gs::tests::missing_capability_tolerated("ffmpeg", "the report has no videos: no ffmpeg command"));
  return false;
}

const std::string& report_dir() {
  static const std::string dir = [] {
    if (const char* d = std::getenv("GS_REPORT_DIR"); d && *d) return std::string(d);
    const std::string tmp = (fs::temp_directory_path() / "gs_report_test_own").string();
    gs::reports::ReportOptions o;
    o.out_dir = tmp;
    o.quick = true;
    o.quiet = true;
    gs::reports::write_report(o);
    return tmp;
  }();
  return dir;
}

gs::reports::ClaimOptions quick() {
  gs::reports::ClaimOptions o;
  o.quick = true;
  return o;
}

const nlohmann::json& claim(const nlohmann::json& claims, const std::string& id) {
  for (const auto& c : claims["claims"])
    if (c["id"] == id) return c;
  throw std::runtime_error("no claim " + id);
}

/// A copy of the report's run folders with only their trajectory.csv and summary.json.
std::string copy_runs(const std::string& name) {
  const fs::path dst = fs::temp_directory_path() / name;
  fs::remove_all(dst);
  for (const auto& e : fs::directory_iterator(report_dir() + "/runs")) {
    if (!e.is_directory()) continue;
    fs::create_directories(dst / e.path().filename());
    for (const char* f : {"trajectory.csv", "summary.json"}) fs::copy_file(e.path() / f, dst / e.path().filename() / f);
  }
  return dst.string();
}

bool is_sheet(const std::string& name) {
  return gs::reports::load_figure_spec(name).kind == gs::reports::FigureKind::sheet;
}

void edit_summary(const std::string& path, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(gs::read_file(path));
  edit(j);
  gs::write_file_atomic(path, j.dump(2));
}

}  // namespace

TEST(HtmlReferences, FindsSrcAndHrefAttributesOnly) {
  const auto refs = gs::reports::html_references(
      R"(<img src="a.png"><a href="b/c.csv">x</a><p data-src="no.png">src="nope"</p><video controls src="v.mp4"></video>)");
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0], "a.png");
  EXPECT_EQ(refs[1], "v.mp4");
  EXPECT_EQ(refs[2], "b/c.csv");
}

TEST(Report, HtmlRefersOnlyToFilesThatExist) {
  const std::string html = gs::read_file(report_dir() + "/index.html");
  const auto refs = gs::reports::html_references(html);
  std::size_t files = 0;
  std::set<std::string> seen;
  for (std::string r : refs) {
    if (r.empty() || r[0] == '#') continue;
    ASSERT_EQ(r.find("://"), std::string::npos) << "external reference " << r;
    if (const auto h = r.find('#'); h != std::string::npos) r.resize(h);
    EXPECT_TRUE(fs::exists(report_dir() + "/" + r)) << "index.html refers to a missing file: " << r;
    ++files;
    seen.insert(r);
  }
  EXPECT_GT(files, 30u);
  // Every figure definition is on the page, with its four files.
  std::set<std::string> defined, listed;
  for (const auto& b : gs::reports::builtin_figures()) defined.insert(b.name);
  for (const std::string& name : gs::reports::report_figure_names()) listed.insert(name);
  EXPECT_EQ(listed, defined) << "report_figure_names() must list every reports/figures/*.toml";
  EXPECT_TRUE(defined.count("rig_door"));
  EXPECT_TRUE(defined.count("fig6") && defined.count("fig7") && defined.count("fig9"));
  const bool gl = has_sheets(html);
  for (const std::string& name : gs::reports::report_figure_names()) {
    if (is_sheet(name)) {
      // A contact sheet is one PNG, on the page when a GL context could be made.
      EXPECT_EQ(seen.count("figures/" + name + ".png"), gl ? 1u : 0u) << name;
      continue;
    }
    for (const char* ext : {".png", ".svg", ".pdf", ".csv"})
      EXPECT_TRUE(seen.count("figures/" + name + ext)) << name << ext << " is not on the page";
  }
  EXPECT_TRUE(seen.count("claims.json"));
}

TEST(Report, WritesEveryFigureAndTheSheetsOrSaysWhyNot) {
  for (const std::string& name : gs::reports::report_figure_names())
    for (const char* ext : {".png", ".svg", ".pdf", ".csv"}) {
      if (is_sheet(name)) continue;
      const fs::path p = fs::path(report_dir()) / "figures" / (name + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 100u) << p;
    }
  const std::string html = gs::read_file(report_dir() + "/index.html");
  const bool gl = has_sheets(html);
  for (const std::string& name : gs::reports::report_figure_names()) {
    if (!is_sheet(name)) continue;
    const fs::path p = fs::path(report_dir()) / "figures" / (name + ".png");
    EXPECT_EQ(fs::exists(p), gl) << p;
    if (!gl) continue;
    // One line of tiles per [[sheet.row]], of the definition's tile size.
    const auto spec = gs::reports::load_figure_spec(name);
    const gs::render::Image img = gs::render::read_png(p.string());
    EXPECT_EQ(img.height, static_cast<int>(spec.sheet.rows.size()) * (spec.sheet.tile_height_px + 8) + 8) << name;
    EXPECT_EQ((img.width - 8) % (spec.sheet.tile_width_px + 8), 0) << name;
    // The page shows it with the definition's title and caption.
    EXPECT_NE(html.find("<b>" + gs::html_escape(spec.title) + "</b> " + gs::html_escape(spec.caption)),
              std::string::npos)
        << name;
  }
  if (gl && has_videos(html))
    for (const char* v :
         {"door_c0.625", "orientation", "translation_p30", "line", "pose-naive", "pose", "rig_door_c0.5_s1"}) {
      const fs::path p = fs::path(report_dir()) / "videos" / (std::string(v) + ".mp4");
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 1000u) << p;
    }
}

TEST(Report, PaperFiguresInOrderThenTheOnesBeyond) {
  const std::string html = gs::read_file(report_dir() + "/index.html");
  std::size_t last = 0;
  for (const char* id : {"fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "rig_door", "beyond"}) {
    const std::size_t p = html.find(std::string("id=\"") + id + "\"");
    ASSERT_NE(p, std::string::npos) << id;
    EXPECT_GT(p, last) << id << " is out of order";
    last = p;
  }
  for (const std::string& name : gs::reports::report_figure_names()) {
    const auto spec = gs::reports::load_figure_spec(name);
    const std::size_t p = html.find("id=\"" + name + "\"");
    ASSERT_NE(p, std::string::npos) << name;
    EXPECT_EQ(p > html.find("id=\"beyond\""), spec.section != "paper") << name;
  }
}

TEST(Report, PageHasClaimsDiscrepanciesVersionsAndSeeds) {
  const std::string html = gs::read_file(report_dir() + "/index.html");
  for (const char* s :
       {"fastest when the swarm pushes at C = 5L/8", "Pose control (Alg. 2) brings",
        "the original simulations (Fig. 2's page) re-run in simulated time", "eq. (9) line law", "Box2D</th><td>2.4",
        "GL_RENDERER", "cairo</th><td>1.", "ffmpeg</th>", "runs/door_noise_c1_s2/scenario.toml", "<th>seed</th>"})
    EXPECT_NE(html.find(s), std::string::npos) << "index.html lacks: " << s;
  // The discrepancies table holds every row of the embedded file, numbered, in order.
  const auto& rows = gs::reports::discrepancies();
  EXPECT_GE(rows.size(), 16u);
  std::size_t last = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row = fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>", i + 1,
                                        gs::html_escape(rows[i].topic), gs::html_escape(rows[i].paper),
                                        gs::html_escape(rows[i].original), gs::html_escape(rows[i].globalswarm));
    const std::size_t p = html.find(row);
    ASSERT_NE(p, std::string::npos) << "index.html lacks discrepancy " << i + 1 << ": " << rows[i].topic;
    EXPECT_GT(p, last) << rows[i].topic;
    last = p;
  }
}

TEST(Report, PoseBenchmarkSubsetWithItsRuleTableAndMap) {
  // Without --pose-benchmark the report runs the first goals of the benchmark itself (4 with
  // --quick) and says so, with the rule before the table.
  const std::string html = gs::read_file(report_dir() + "/index.html");
  const std::size_t section = html.find("id=\"pose-benchmark\""), subset = html.find("A subset run by this report"),
                    rule = html.find("<b>Rule.</b> A run succeeds when it holds its goal", section),
                    table = html.find("<th>controller</th><th>start</th>", section);
  ASSERT_NE(section, std::string::npos);
  ASSERT_NE(subset, std::string::npos);
  ASSERT_NE(rule, std::string::npos);
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(subset, rule);
  EXPECT_LT(rule, table);
  const nlohmann::json pb = nlohmann::json::parse(gs::read_file(report_dir() + "/pose_benchmark.json"));
  EXPECT_FALSE(pb["from_sweeps"].get<bool>());
  ASSERT_EQ(pb["rows"].size(), 1u);
  EXPECT_EQ(pb["rows"][0]["runs"], 4);
  EXPECT_EQ(pb["sources"][0]["source"], "runs/pose_goal_*");
  std::size_t counted = pb["rows"][0]["held"].get<std::size_t>() + pb["rows"][0]["errors"].get<std::size_t>();
  for (const auto& [cause, n] : pb["rows"][0]["failures"].items()) counted += n.get<std::size_t>();
  EXPECT_EQ(counted, 4u);
  for (int g = 1; g <= 4; ++g) {
    const std::string run = fmt::format("runs/pose_goal_{:02}/summary.json", g);
    EXPECT_TRUE(fs::exists(report_dir() + "/" + run)) << run;
    EXPECT_NE(html.find(fmt::format("<tr><td>pose_goal_{:02}</td>", g)), std::string::npos) << "not listed: " << run;
  }
  for (const char* f : {"figures/pose_success_map.png", "figures/pose_success_map.svg", "figures/pose_success_map.pdf",
                        "pose_benchmark_runs.csv"}) {
    EXPECT_TRUE(fs::exists(report_dir() + "/" + f)) << f;
    EXPECT_NE(html.find(f), std::string::npos) << f;
  }
}

TEST(Claims, EqualThoseRecomputedFromTheWrittenRuns) {
  const nlohmann::json written = nlohmann::json::parse(gs::read_file(report_dir() + "/claims.json"));
  const nlohmann::json again = compute_claims(report_dir() + "/runs", quick());
  EXPECT_EQ(written, again);
  // Every claim of the paper the report tests, and the §V hardware claim, has its row.
  std::set<std::string> ids;
  for (const auto& c : written["claims"]) ids.insert(c["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"fastest_turning", "end_loses_robots", "dtheta_converges", "line_reached",
                                        "pose_reached", "perpendicular_splits_less", "rig_half_turns_door",
                                        "original_fastest"}));
  ASSERT_EQ(written["claims"].size(), 8u);
  EXPECT_EQ(written["seeds"], 5) << "--quick measures each claim over 5 seeds";
  for (const auto& c : written["claims"]) {
    EXPECT_TRUE(c["verdict"] == "agree" || c["verdict"] == "disagree" || c["verdict"] == "inconclusive") << c.dump();
    EXPECT_GE(c["seeds"].size(), 5u) << c["id"];
    EXPECT_GE(c["runs"].size(), 5u) << c["id"];
    EXPECT_FALSE(c["measured"].get<std::string>().empty());
    EXPECT_NE(c["rule"].get<std::string>().find("Agree when"), std::string::npos) << c["id"];
  }
  // 5 C values x 2 reference times, 5 translation start angles, the orientation's first target,
  // line following at 20 and 40 s (the quick line run lasts 40 s).
  EXPECT_EQ(written["reference"].size(), 18u);
  std::set<std::string> sources;
  for (const auto& r : written["reference"]) sources.insert(r["source"].get<std::string>());
  const gs::reports::ReferenceValues& ref = gs::reports::reference_values();
  EXPECT_EQ(sources, (std::set<std::string>{ref.door_angle.source.source, ref.translation_x.source.source,
                                            ref.orientation_first_target.source.source, ref.line_x.source.source}));
}

TEST(Claims, TheDoorSectionHasEveryPointAndTheSweepsOptimum) {
  const nlohmann::json written = nlohmann::json::parse(gs::read_file(report_dir() + "/claims.json"));
  const nlohmann::json& door = written["door"];
  std::vector<std::string> labels;
  for (const auto& p : door["points"]) {
    labels.push_back(p["label"].get<std::string>());
    EXPECT_EQ(p["rate_deg_per_s"]["n"], 5);
    EXPECT_LE(p["rate_deg_per_s"]["lo"].get<double>(), p["rate_deg_per_s"]["mean"].get<double>());
    EXPECT_GE(p["rate_deg_per_s"]["hi"].get<double>(), p["rate_deg_per_s"]["mean"].get<double>());
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"L/2", "7L/12", "5L/8", "3L/4", "L"}));
  const nlohmann::json& sw = door["sweep"];
  const auto c = sw["c"].get<std::vector<double>>();
  EXPECT_EQ(c, (std::vector<double>{0.3, 0.5, 0.5833333333333334, 0.625, 0.7, 0.75, 0.9, 1.0}));
  const double best = sw["optimum_c"].get<double>(), lo = sw["optimum_lo"].get<double>(),
               hi = sw["optimum_hi"].get<double>();
  // The optimum is the largest mean, inside its own bootstrap interval.
  const auto mean = sw["mean"].get<std::vector<double>>();
  EXPECT_EQ(best, c[std::max_element(mean.begin(), mean.end()) - mean.begin()]);
  EXPECT_LE(lo, best);
  EXPECT_GE(hi, best);
  double share = 0;
  for (const auto& x : sw["optimum_share"]) share += x.get<double>();
  EXPECT_NEAR(share, 1.0, 1e-9);
  // Its figure is on the page, with the method stated before the claims.
  const std::string html = gs::read_file(report_dir() + "/index.html");
  EXPECT_TRUE(fs::exists(report_dir() + "/figures/door_c_band.png"));
  EXPECT_NE(html.find("figures/door_c_band.png"), std::string::npos);
  EXPECT_LT(html.find("Welch"), html.find("id=\"claim-fastest_turning\""));
}

TEST(Claims, VerdictsFollowTheRuns) {
  const std::string runs = copy_runs("gs_report_claims_edit");
  const nlohmann::json before = compute_claims(runs, quick());

  // The pose outcomes' "held" decides the pose claim ("reached", a moment within a looser
  // tolerance, does not). None held: 0 of 5, Wilson [0, 0.43], below 0.75: "disagree", with the
  // failures counted by cause. All held: 5 of 5, Wilson [0.57, 1], holds 0.75: "inconclusive".
  auto set_held = [&](bool held) {
    for (int s = 1; s <= 5; ++s)
      edit_summary(runs + "/pose_noise_s" + std::to_string(s) + "/summary.json", [&](nlohmann::json& j) {
        j["outcome"]["held"] = held;
        j["outcome"]["reached"] = !held;
        j["outcome"]["time_to_goal_s"] = held ? nlohmann::json(10.0 + s) : nlohmann::json(nullptr);
        j["outcome"]["failure"] = held ? nlohmann::json(nullptr) : nlohmann::json(s <= 2 ? "wall" : "timeout");
      });
  };
  set_held(false);
  const nlohmann::json none = claim(compute_claims(runs, quick()), "pose_reached");
  EXPECT_EQ(none["verdict"], "disagree");
  EXPECT_EQ(none["values"]["failures"], (nlohmann::json{{"wall", 2}, {"split", 0}, {"timeout", 3}}));
  EXPECT_NE(none["rule"].get<std::string>().find("within 1 m of the goal on each world axis and its axis within 5°"),
            std::string::npos)
      << none["rule"];
  set_held(true);
  // A translation start angle whose runs end 25° off makes the Δθ claim fail.
  for (const char* r : {"translation_noise_p15_s2", "translation_noise_p15_s7"})
    edit_summary(runs + "/" + r + "/summary.json",
                 [](nlohmann::json& j) { j["outcome"]["final_abs_dtheta_deg"] = 25.0; });
  const nlohmann::json after = compute_claims(runs, quick());
  EXPECT_EQ(claim(after, "pose_reached")["verdict"], "inconclusive");
  EXPECT_EQ(claim(after, "pose_reached")["values"]["held"], 5);
  EXPECT_NEAR(claim(after, "pose_reached")["values"]["held_fraction"]["lo"].get<double>(), 0.5655, 1e-4);
  EXPECT_EQ(claim(after, "pose_reached")["values"]["time_to_goal_s"]["mean"], 13.0);  // 11, 12, ..., 15
  EXPECT_EQ(claim(after, "dtheta_converges")["verdict"], "disagree");
  EXPECT_EQ(claim(after, "dtheta_converges")["values"]["15"]["final_abs_dtheta_deg"]["mean"], 25.0);

  // Swapping the naive and the perpendicular runs swaps the measured split fractions.
  for (int k = 1; k <= 5; ++k) {
    const std::string a = runs + "/pose_noise_s" + std::to_string(k),
                      b = runs + "/pose_naive_noise_s" + std::to_string(k);
    fs::rename(a, a + ".tmp");
    fs::rename(b, a);
    fs::rename(a + ".tmp", b);
  }
  const nlohmann::json swapped = compute_claims(runs, quick());
  const auto& b = claim(before, "perpendicular_splits_less")["values"];
  const auto& s = claim(swapped, "perpendicular_splits_less")["values"];
  EXPECT_EQ(s["regather_fraction_naive"]["samples"], b["regather_fraction_perpendicular"]["samples"]);
  EXPECT_EQ(s["regather_fraction_perpendicular"]["samples"], b["regather_fraction_naive"]["samples"]);
  const std::string vb = claim(before, "perpendicular_splits_less")["verdict"];
  const std::string vs = claim(swapped, "perpendicular_splits_less")["verdict"];
  if (vb == "agree") EXPECT_EQ(vs, "disagree");
  if (vb == "disagree") EXPECT_EQ(vs, "agree");
  if (vb == "inconclusive") EXPECT_EQ(vs, "inconclusive");
  // Swapping the rig's C = L and C = L/2 runs swaps the measured angles and flips the verdict.
  const nlohmann::json& rig = claim(before, "rig_half_turns_door");
  const int n_rig = static_cast<int>(rig["values"]["turned_deg_C_L"]["n"].get<std::size_t>());
  ASSERT_GE(n_rig, 1);
  for (int k = 1; k <= n_rig; ++k) {
    const std::string a = runs + "/rig_door_c1_s" + std::to_string(k),
                      b = runs + "/rig_door_c0.5_s" + std::to_string(k);
    fs::rename(a, a + ".tmp");
    fs::rename(b, a);
    fs::rename(a + ".tmp", b);
  }
  const nlohmann::json rig_swapped = compute_claims(runs, quick());
  const auto& rs = claim(rig_swapped, "rig_half_turns_door");
  EXPECT_EQ(rs["values"]["turned_deg_C_L2"]["samples"], rig["values"]["turned_deg_C_L"]["samples"]);
  EXPECT_EQ(rs["values"]["turned_deg_C_L"]["samples"], rig["values"]["turned_deg_C_L2"]["samples"]);
  if (rig["verdict"] == "agree") {
    EXPECT_EQ(rs["verdict"], "disagree");
  }
  EXPECT_EQ(rs["values"]["difference"]["value"].get<double>(), -rig["values"]["difference"]["value"].get<double>());
  fs::remove_all(runs);
}

TEST(Claims, AMissingRunIsAnErrorNamingTheFile) {
  const std::string runs = copy_runs("gs_report_claims_missing");
  fs::remove(runs + "/line_noise_s3/summary.json");
  try {
    compute_claims(runs, quick());
    FAIL() << "no error";
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line_noise_s3/summary.json"), std::string::npos) << e.what();
  }
  fs::remove_all(runs);
}
