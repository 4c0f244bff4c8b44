// SPDX-License-Identifier: MIT
// Scenario <-> TOML. Every field is listed once, in visit_fields(); a reader and a writer walk
// that one list, so a field cannot be readable but not written, or written with another unit.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/geometry.h"
#include "core/input_limits.h"
#include "core/toml_parse.h"
#include "core/toml_text.h"
#include "core/scenario.h"

namespace gs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Why a range is what it is, appended to an out-of-range message. The project maps 1 m to one
// Box2D length unit (core/physics.cpp passes metres straight to Box2D), so Box2D's own guidance,
// stated in its units, applies to the metre values here.
const std::map<std::string, std::string>& range_reasons() {
  static const std::map<std::string, std::string> m = {
      {"robots.count",
       fmt::format("a scenario needs at least one robot, and at most {} (README, \"Input limits\": Box2D keeps "
                   "every body and contact in memory and a larger swarm does not finish in useful time); refused "
                   "before anything is allocated",
                   kMaxRobots)},
      {"robots.radius_m",
       "Box2D (1 m = 1 unit here) resolves moving bodies of 0.01 to 10 units: smaller discs are below its "
       "contact slop (0.005) and tunnel and jitter, larger ones respond sluggishly and lose float precision"},
      {"robots.density_kg_m2", "a density <= 0 gives Box2D a massless body that it cannot accelerate with a force"},
      {"object.density_kg_m2", "a density <= 0 gives Box2D a massless body that it cannot accelerate with a force"},
      {"object.length_m",
       "Box2D (1 m = 1 unit) handles moving boxes of 0.01 to 50 units; thinner ones are below its polygon skin "
       "(0.01) and longer ones lose float precision"},
      {"object.width_m",
       "Box2D (1 m = 1 unit) handles moving boxes of 0.01 to 50 units; thinner ones are below its polygon skin "
       "(0.01) and longer ones lose float precision"},
      {"object.pivot_radius_m", "Box2D (1 m = 1 unit) handles discs of 0.01 to 100 units"},
      {"physics.dt_s",
       "the step must be > 0, and Box2D's solver misbehaves above 0.1 s per step: contacts are resolved "
       "once per step, so bodies overlap and explode"},
      {"physics.velocity_iterations",
       "Box2D needs at least 1 solver iteration (8 is its default); more than 1000 only costs time"},
      {"physics.position_iterations",
       "Box2D needs at least 1 solver iteration (3 is its default); more than 1000 only costs time"},
  };
  return m;
}

template <class E>
struct EnumNames {
  std::vector<std::pair<E, const char*>> names;
};

const EnumNames<Layout> kLayout{{{Layout::grid, "grid"}, {Layout::random, "random"}}};
const EnumNames<ObjectKind> kObjectKind{
    {{ObjectKind::none, "none"}, {ObjectKind::rectangle, "rectangle"}, {ObjectKind::door, "door"}}};
const EnumNames<RobotDynamics> kDynamics{
    {{RobotDynamics::overdamped, "overdamped"}, {RobotDynamics::damped, "damped"}}};
const EnumNames<ObjectContact> kContact{{{ObjectContact::quasistatic, "quasistatic"},
                                         {ObjectContact::damped, "damped"},
                                         {ObjectContact::coulomb, "coulomb"}}};
const EnumNames<PositionCorrection> kCorrection{
    {{PositionCorrection::box2d, "box2d"}, {PositionCorrection::equalized, "equalized"}}};
const EnumNames<RobotInput> kInput{{{RobotInput::force, "force"}, {RobotInput::lights, "lights"}}};
const EnumNames<LightChoice> kLightChoice{{{LightChoice::nearest, "nearest"}, {LightChoice::share, "share"}}};
const EnumNames<ControllerType> kController{{{ControllerType::mean, "mean"},
                                             {ControllerType::torque, "torque"},
                                             {ControllerType::orientation, "orientation"},
                                             {ControllerType::translation, "translation"},
                                             {ControllerType::line, "line"},
                                             {ControllerType::pose_naive, "pose-naive"},
                                             {ControllerType::pose, "pose"},
                                             {ControllerType::pose_prev, "pose-prev"}}};
const EnumNames<CornerRule> kCorner{
    {{CornerRule::fixed, "fixed"}, {CornerRule::by_target, "by-target"}, {CornerRule::behind, "behind"}}};

// The one list of fields. V provides section(name, comment) and field(key, ref, comment, ...).
template <class V>
void visit_fields(V& v, Scenario& s) {
  v.section("scenario", "");
  v.str("name", s.name, "scenario name, used in summaries and reports");
  v.str("description", s.description, "free text");

  auto& w = s.workspace;
  v.section("workspace", "rectangular workspace [0, width] x [0, height], y up");
  v.num("width_m", w.width_m, "m", 0.5, 1e4);
  v.num("height_m", w.height_m, "m", 0.5, 1e4);
  v.num("wall_inset_m", w.wall_inset_m, "m; the free region is [inset, size - inset]", 0.0, 10.0);
  v.num("wall_friction", w.wall_friction, "Box2D friction coefficient", 0.0, 100.0);
  v.num("wall_restitution", w.wall_restitution, "", 0.0, 1.0);

  auto& r = s.robots;
  v.section("robots", "disc robots; all receive the same global input");
  v.integer("count", r.count, "robots", 1, kMaxRobots);
  v.num("radius_m", r.radius_m, "m (Box2D is tuned for 0.01-10 m bodies)", 0.01, 10.0);
  v.num("density_kg_m2", r.density_kg_m2, "kg/m^2 (must be > 0)", 1e-6, 1e6);
  v.num("friction", r.friction, "Box2D friction coefficient", 0.0, 100.0);
  v.num("restitution", r.restitution, "", 0.0, 1.0);
  v.enumeration("layout", r.layout, kLayout, "start layout");
  v.num("grid_x0_m", r.grid_x0_m, "m, centre of robot 0", -kInf, kInf);
  v.num("grid_y0_m", r.grid_y0_m, "m, centre of robot 0; rows fill toward +y", -kInf, kInf);
  v.integer("grid_columns", r.grid_columns, "robots per row", 1, 100000);
  v.num("grid_pitch_m", r.grid_pitch_m, "m between centres", 0.0, 100.0);
  v.num("box_x0_m", r.box_x0_m, "m, random layout box", -kInf, kInf);
  v.num("box_y0_m", r.box_y0_m, "m", -kInf, kInf);
  v.num("box_x1_m", r.box_x1_m, "m", -kInf, kInf);
  v.num("box_y1_m", r.box_y1_m, "m", -kInf, kInf);

  auto& o = s.object;
  v.section("object", "the manipulated object: a free rectangle or a hinged door");
  v.enumeration("kind", o.kind, kObjectKind, "");
  v.num("length_m", o.length_m, "m, along the major axis", 0.01, 50.0);
  v.num("width_m", o.width_m, "m, along the minor axis", 0.01, 50.0);
  v.num("x_m", o.x_m, "m, centre of mass at start (rectangle)", -kInf, kInf);
  v.num("y_m", o.y_m, "m", -kInf, kInf);
  v.num("theta_rad", o.theta_rad, "rad, major-axis angle from +x at start", -100.0, 100.0);
  v.num("density_kg_m2", o.density_kg_m2, "kg/m^2 (must be > 0)", 1e-6, 1e6);
  v.num("friction", o.friction, "Box2D friction coefficient", 0.0, 100.0);
  v.num("restitution", o.restitution, "", 0.0, 1.0);
  v.num("pivot_x_m", o.pivot_x_m, "m, door hinge point", -kInf, kInf);
  v.num("pivot_y_m", o.pivot_y_m, "m", -kInf, kInf);
  v.num("pivot_radius_m", o.pivot_radius_m, "m, static pivot disc (collides with robots)", 0.01, 100.0);

  auto& p = s.physics;
  v.section("physics", "Box2D 2.4.1, zero gravity");
  v.num("dt_s", p.dt_s, "s per step (Box2D misbehaves above 0.1 s)", 1e-5, 0.1);
  v.integer("velocity_iterations", p.velocity_iterations, "", 1, 1000);
  v.integer("position_iterations", p.position_iterations, "", 1, 1000);
  v.boolean("continuous", p.continuous, "Box2D continuous collision against static bodies");
  v.enumeration("position_correction", p.position_correction, kCorrection,
                "\"box2d\" (2.4.1, by inverse mass) or \"equalized\" (Box2dWeb 2.1a, the original's)");
  v.enumeration("robot_dynamics", p.robot_dynamics, kDynamics, "");
  v.num("robot_damping_per_s", p.robot_damping_per_s, "1/s, Box2D 2.4 linear damping", 0.0, 1e4);
  v.enumeration("object_contact", p.object_contact, kContact, "object-ground contact model");
  v.num("object_damping_per_s", p.object_damping_per_s, "1/s (damped)", 0.0, 1e4);
  v.num("object_ground_friction", p.object_ground_friction, "Coulomb mu (coulomb)", 0.0, 100.0);
  v.num("gravity_mps2", p.gravity_mps2, "m/s^2, normal force of ground friction only", 0.0, 1000.0);
  v.enumeration("input", p.input, kInput, "\"force\" (u on every robot) or \"lights\" (kilobot rig)");

  v.section("noise", "");
  v.num("brownian_force_N", s.noise.brownian_force_N, "N, per robot per step; 0 = off", 0.0, 1e6);

  auto& rd = s.run;
  v.section("run", "");
  v.num("duration_s", rd.duration_s, "s of simulated time", 0.0, 1e7);
  v.u64("seed", rd.seed, "random seed (layout, noise)");
  v.integer("log_every", rd.log_every, "steps between trajectory.csv rows", 1, 1000000);
  v.integer("robots_every", rd.robots_every, "steps between robots.csv frames", 1, 1000000);

  auto& c = s.controller;
  v.section("controller", "goal law for the swarm mean, then PD control of the mean (eq. 4)");
  v.enumeration("type", c.type, kController, "");
  v.num("kp_N_per_m", c.kp_N_per_m, "N/m, eq. (4)", 0.0, 1e6);
  v.num("kd_N_s_per_m", c.kd_N_s_per_m, "N s/m, eq. (4)", 0.0, 1e6);
  v.num("goal_x_m", c.goal_x_m, "m (mean)", -kInf, kInf);
  v.num("goal_y_m", c.goal_y_m, "m (mean)", -kInf, kInf);
  v.num("C", c.C, "torque: push point as a fraction of the door length L, from the pivot", 0.0, 2.0);
  v.str("torque_law", c.torque_law, "\"paper\" (eq. 5) or \"original\"");
  v.str("orientation_law", c.orientation_law, "\"eq6\" or \"fixed-point\"");
  v.num("k_orient_m_per_rad", c.k_orient_m_per_rad, "m/rad, eq. (6)", 0.0, 1e6);
  v.num("orient_clamp_m", c.orient_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("fixed_point_along_m", c.fixed_point_along_m, "m", 0.0, 1e6);
  v.num("fixed_point_across_m", c.fixed_point_across_m, "m", 0.0, 1e6);
  v.list("targets_rad", c.targets_rad, "rad, major-axis targets, cycled");
  v.integer("target_every_steps", c.target_every_steps, "steps; 0 = keep the first target", 0, 100000000);
  v.num("reached_tol_rad", c.reached_tol_rad, "rad", 0.0, 3.2);
  v.boolean("park_when_reached", c.park_when_reached, "latch reached, park the swarm");
  v.num("park_x_m", c.park_x_m, "m", -kInf, kInf);
  v.num("park_y_m", c.park_y_m, "m", -kInf, kInf);
  v.num("park_alt_x_m", c.park_alt_x_m, "m, park point for targets >= 90 deg", -kInf, kInf);
  v.num("park_alt_y_m", c.park_alt_y_m, "m", -kInf, kInf);
  v.num("k_tau_m_per_rad", c.k_tau_m_per_rad, "m/rad, eq. (7)", 0.0, 1e6);
  v.num("k_tau_clamp_m", c.k_tau_clamp_m, "m, eq. (7) offset clamp; 0 = none", 0.0, 1e6);
  v.num("goal_theta_rad", c.goal_theta_rad, "rad, translation target", -100.0, 100.0);
  v.num("push_dir_rad", c.push_dir_rad, "rad, translation push direction", -100.0, 100.0);
  v.num("line_a", c.line_a, "line a x + b y + c = 0", -1e6, 1e6);
  v.num("line_b", c.line_b, "", -1e6, 1e6);
  v.num("line_c", c.line_c, "m", -1e9, 1e9);
  v.str("line_law", c.line_law, "\"paper\" (eq. 9) or \"original\"");
  v.num("k_line", c.k_line, "K_p of eq. (9)", -1e6, 1e6);
  v.num("k_line_tau_m_per_rad", c.k_line_tau_m_per_rad, "m/rad, K_tau of eq. (9)", 0.0, 1e6);
  v.num("line_clamp_m", c.line_clamp_m, "m (original)", 0.0, 1e6);
  v.num("approach_theta_rad", c.approach_theta_rad, "rad (original)", -100.0, 100.0);
  v.num("approach_tol_m", c.approach_tol_m, "m (original)", 0.0, 1e6);
  v.num("pose_x_m", c.pose_x_m, "m, goal pose", -kInf, kInf);
  v.num("pose_y_m", c.pose_y_m, "m", -kInf, kInf);
  v.num("pose_theta_rad", c.pose_theta_rad, "rad, goal major-axis angle", -100.0, 100.0);
  v.num("alg2_C_m", c.alg2_C_m, "m, Alg. 2 switch distance (C < 1)", 0.0, 1e6);
  v.num("alg2_orient_enter_rad", c.alg2_orient_enter_rad, "rad, Alg. 2: turn in place above this axis error", 0.0,
        1.5707963267948966);
  v.num("alg2_orient_exit_rad", c.alg2_orient_exit_rad, "rad, Alg. 2: stop turning below this axis error", 0.0,
        1.5707963267948966);
  v.num("T_x_m", c.T_x_m, "m, Alg. 1", 0.0, 1e6);
  v.num("T_y_m", c.T_y_m, "m, Alg. 1", 0.0, 1e6);
  v.num("T_theta_rad", c.T_theta_rad, "rad, Alg. 1", 0.0, 3.2);
  v.num("stop_radius_m", c.stop_radius_m, "m, force off near the goal; 0 = never", 0.0, 1e6);

  auto& h = c.hysteresis;
  v.section("controller.hysteresis", "variance control: regather in a corner");
  v.boolean("enabled", h.enabled, "");
  v.num("var_max_m2", h.var_max_m2, "m^2, enter when either variance exceeds", 0.0, 1e9);
  v.num("var_min_m2", h.var_min_m2, "m^2, leave when both are below", 0.0, 1e9);
  v.num("reach_trigger_m", h.reach_trigger_m, "m, enter when the mean reaches its goal; 0 = off", 0.0, 1e6);
  v.enumeration("corner_rule", h.corner_rule, kCorner,
                "\"fixed\", \"by-target\" or \"behind\" (the workspace corner behind the push)");
  v.num("corner_x_m", h.corner_x_m, "m", -kInf, kInf);
  v.num("corner_y_m", h.corner_y_m, "m", -kInf, kInf);
  v.num("corner_alt_x_m", h.corner_alt_x_m, "m, by-target: for targets >= 90 deg", -kInf, kInf);
  v.num("corner_alt_y_m", h.corner_alt_y_m, "m", -kInf, kInf);

  auto& rig = s.rig;
  v.section("rig", "kilobot rig (lights mode): table frame, origin at its south-west corner");
  v.num("table_width_m", rig.table_width_m, "m, along x (east)", 0.01, 1e4);
  v.num("table_height_m", rig.table_height_m, "m, along y (north)", 0.01, 1e4);
  v.num("light_square_m", rig.light_square_m, "m, lights at the vertices of this square, centred", 0.0, 1e5);
  v.num("light_height_m", rig.light_height_m, "m, above the table", 0.0, 1e5);
  v.list("light_x_m", rig.light_x_m, "m, 8 explicit positions N..NW, or [] for the square");
  v.list("light_y_m", rig.light_y_m, "m");
  v.list("light_z_m", rig.light_z_m, "m, heights");

  auto& kb = s.kilobot;
  v.section("kilobot", "kilobot model (lights mode)");
  v.num("speed_mps", kb.speed_mps, "m/s, terminal speed toward the lit lights", 1e-6, 100.0);
  v.num("response_time_s", kb.response_time_s, "s, first-order time constant (damping 1/tau)", 1e-3, 1e4);
  v.num("heading_noise_rad", kb.heading_noise_rad, "rad, sd per robot per step", 0.0, 3.2);
  v.enumeration("light_choice", kb.light_choice, kLightChoice, "\"nearest\" or \"share\"");
  v.num("share_period_s", kb.share_period_s, "s, period of time sharing (share)", 1e-3, 1e4);
  v.list("program_masks", kb.program_masks, "light masks 0..255 lit in turn (replaces the controller); [] = off");
  v.num("program_period_s", kb.program_period_s, "s per program mask", 1e-3, 1e6);

  v.section("calibration", "");
  v.str("file", s.calibration_file, "calibration loaded with --calibration (provenance)");
}

// ---- writer ----
struct Writer {
  std::ostringstream out;
  void section(const char* name, const char* comment) {
    out << "\n[" << name << "]";
    if (*comment) out << "  # " << comment;
    out << "\n";
  }
  void line(const char* key, const std::string& value, const std::string& comment) {
    std::string l = fmt::format("{} = {}", key, value);
    if (!comment.empty()) l = fmt::format("{:<40} # {}", l, comment);
    out << l << "\n";
  }
  void num(const char* k, double& x, const char* unit, double, double) { line(k, toml_double(x), unit); }
  void integer(const char* k, int& x, const char* c, long, long) { line(k, std::to_string(x), c); }
  void u64(const char* k, unsigned long long& x, const char* c) { line(k, std::to_string(x), c); }
  void boolean(const char* k, bool& x, const char* c) { line(k, x ? "true" : "false", c); }
  void str(const char* k, std::string& x, const char* c) { line(k, toml_string(x), c); }
  void list(const char* k, std::vector<double>& x, const char* c) {
    std::string v = "[";
    for (std::size_t i = 0; i < x.size(); ++i) v += (i ? ", " : "") + toml_double(x[i]);
    line(k, v + "]", c);
  }
  template <class E>
  void enumeration(const char* k, E& x, const EnumNames<E>& names, const char* c) {
    for (auto& [e, n] : names.names)
      if (e == x) line(k, toml_string(n), c);
  }
};

// Where each field was last set ("robots.count" -> its file or --set override, and line), so
// that validation, which sees only the finished Scenario, can name the line too.
struct Origin {
  std::string source;
  long line = 0;
  long order = 0;  // fields set later (overrides come after the file) have a larger order
};
struct Origins {
  std::map<std::string, Origin> of;
  long next = 0;
  void set(const std::string& field, const std::string& source, long line) { of[field] = {source, line, ++next}; }
  const Origin* find(const std::string& field) const {
    auto it = of.find(field);
    return it == of.end() ? nullptr : &it->second;
  }
};

// ---- reader ----
struct Reader {
  const toml::table& root;
  std::string source;
  std::string sec;
  const toml::table* table = nullptr;
  std::set<std::string> known;  // "section.key" and section names
  Origins* origins = nullptr;

  std::string why(const char* key) const {
    auto it = range_reasons().find(sec + "." + key);
    return it == range_reasons().end() ? std::string() : ": " + it->second;
  }
  long line_of(const toml::node& n) const { return static_cast<long>(n.source().begin.line); }
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& msg) const {
    input_error(source, line_of(n), sec + "." + key, msg);
  }

  void section(const char* name, const char*) {
    sec = name;
    known.insert(sec);
    table = nullptr;
    const toml::node* n = root.at_path(name).node();
    if (!n) return;
    table = n->as_table();
    if (!table) input_error(source, line_of(*n), sec, "expected a table [" + sec + "]");
  }
  const toml::node* get(const char* key) {
    known.insert(sec + "." + key);
    if (!table) return nullptr;
    const toml::node* n = table->get(key);
    if (n && origins) origins->set(sec + "." + key, source, line_of(*n));
    return n;
  }
  void num(const char* k, double& x, const char*, double lo, double hi) {
    auto* n = get(k);
    if (!n) return;
    double v;
    if (auto f = n->as_floating_point()) v = f->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else fail(*n, k, fmt::format("expected a number, found {}", type_name(*n)));
    if (!std::isfinite(v)) fail(*n, k, "must be finite (found nan or inf)");
    if (v < lo || v > hi) fail(*n, k, fmt::format("{} is out of range [{}, {}]{}", toml_double(v), lo, hi, why(k)));
    x = v;
  }
  void integer(const char* k, int& x, const char*, long lo, long hi) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, k, fmt::format("expected an integer, found {}", type_name(*n)));
    long long v = i->get();
    if (v < lo || v > hi) fail(*n, k, fmt::format("{} is out of range [{}, {}]{}", v, lo, hi, why(k)));
    x = static_cast<int>(v);
  }
  void u64(const char* k, unsigned long long& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, k, fmt::format("expected an integer, found {}", type_name(*n)));
    if (i->get() < 0) fail(*n, k, "must not be negative");
    x = static_cast<unsigned long long>(i->get());
  }
  void boolean(const char* k, bool& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto b = n->as_boolean();
    if (!b) fail(*n, k, fmt::format("expected true or false, found {}", type_name(*n)));
    x = b->get();
  }
  void str(const char* k, std::string& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto s = n->as_string();
    if (!s) fail(*n, k, fmt::format("expected a string, found {}", type_name(*n)));
    x = s->get();
  }
  void list(const char* k, std::vector<double>& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto a = n->as_array();
    if (!a) fail(*n, k, fmt::format("expected an array of numbers, found {}", type_name(*n)));
    std::vector<double> out;
    for (auto& e : *a) {
      double v;
      if (auto f = e.as_floating_point()) v = f->get();
      else if (auto i = e.as_integer()) v = static_cast<double>(i->get());
      else fail(e, k, "expected an array of numbers");
      if (!std::isfinite(v)) fail(e, k, "must be finite (found nan or inf)");
      out.push_back(v);
    }
    x = std::move(out);
  }
  template <class E>
  void enumeration(const char* k, E& x, const EnumNames<E>& names, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto s = n->as_string();
    std::string allowed;
    for (auto& [e, nm] : names.names) allowed += (allowed.empty() ? "" : ", ") + std::string("\"") + nm + "\"";
    if (!s) fail(*n, k, "expected one of " + allowed);
    for (auto& [e, nm] : names.names)
      if (s->get() == nm) {
        x = e;
        return;
      }
    fail(*n, k, "unknown value \"" + s->get() + "\"; expected one of " + allowed);
  }
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date or time";
    }
  }
  // Reports the first key of the document that no field claimed.
  void check_unknown(const toml::table& t, const std::string& prefix) {
    for (auto& [key, node] : t) {
      std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      if (!known.count(path)) input_error(source, line_of(node), path, "unknown key");
      if (auto sub = node.as_table()) check_unknown(*sub, path);
    }
  }
};

void apply(const toml::table& doc, const std::string& source, Scenario& s, Origins& origins) {
  Reader r{doc, source, {}, nullptr, {}, &origins};
  visit_fields(r, s);
  r.check_unknown(doc, "");
}

// Start layouts and sizes that Box2D cannot resolve. `bad(field, message)` throws.
template <class Bad>
void validate_bodies(const Scenario& s, const Origins& origins, Bad&& bad) {
  const auto& w = s.workspace;
  const auto& r = s.robots;
  const double x_lo = w.wall_inset_m, x_hi = w.width_m - w.wall_inset_m;
  const double y_lo = w.wall_inset_m, y_hi = w.height_m - w.wall_inset_m;
  const double free_w = x_hi - x_lo, free_h = y_hi - y_lo;
  // Box2D stores positions as 32-bit floats: at coordinate X the resolution is X * 1.2e-7 units.
  const double extent = std::max(w.width_m, w.height_m);
  if (r.radius_m < 1e-4 * extent)
    bad("robots.radius_m", fmt::format("{} m is too small for a {} m workspace: Box2D stores positions as 32-bit "
                                       "floats (1 m = 1 unit), whose resolution there is {:.2g} m; the radius "
                                       "must be at least 1e-4 of the workspace's largest side ({} m)",
                                       r.radius_m, extent, extent * 1.2e-7, 1e-4 * extent));
  // No layout can place more discs than the densest packing (hexagonal, pi / sqrt(12) of the area).
  const double disc_m2 = kPi * r.radius_m * r.radius_m;
  const double max_fit = 0.9069 * free_w * free_h / disc_m2;
  if (double(r.count) > max_fit)
    bad("robots.count", fmt::format("{} robots of radius {} m cannot fit in the {} x {} m free region: even the "
                                    "densest packing holds at most {:.0f}",
                                    r.count, r.radius_m, free_w, free_h, std::floor(max_fit)));
  // Box2D's position solver removes 20 % of an overlap per iteration (Baumgarte 0.2), at most
  // 0.2 units (b2_maxLinearCorrection), leaving 0.005 units (b2_linearSlop). An overlap of 5 % of
  // a diameter is gone within the first step; deeper start overlaps pack the grid under pressure
  // and throw the robots apart.
  const double slop_m = std::max(0.005, 0.05 * 2 * r.radius_m);
  if (r.layout == Layout::grid) {
    if (r.count > 1 && r.grid_pitch_m < 2 * r.radius_m - slop_m)
      bad("robots.grid_pitch_m",
          fmt::format("{} m is less than a robot diameter ({} m) minus the overlap Box2D's solver resolves at "
                      "the start ({:.3g} m, 5 % of a diameter): the robots would be thrown apart",
                      r.grid_pitch_m, 2 * r.radius_m, slop_m));
    // Robot i starts at (x0 + pitch (i % columns), y0 + pitch (i / columns)), computed as
    // robot_start_positions does; a centre outside the free region (as World checks it) would
    // start inside a wall. Row 1 is the longest (min(count, columns) robots), the last row the
    // highest. The field named is the key placing that row that the input set last (an override
    // of robots.count in a sweep rather than the file's grid_y0_m), else the row's start.
    const long cols = std::min<long>(r.count, r.grid_columns);
    const long rows = (long(r.count) + r.grid_columns - 1) / r.grid_columns;
    const double x_end = r.grid_x0_m + r.grid_pitch_m * double(cols - 1);
    const double y_end = r.grid_y0_m + r.grid_pitch_m * double(rows - 1);
    const double lo = w.wall_inset_m - 1e-9;
    auto key = [&](std::initializer_list<const char*> keys) {
      const char* last = *keys.begin();
      long order = 0;
      for (const char* k : keys)
        if (const Origin* o = origins.find(k); o && o->order > order) {
          last = k;
          order = o->order;
        }
      return std::string(last);
    };
    const std::string x_region = fmt::format(
        "the free region [{:.6g}, {:.6g}] m of the robots' centres (workspace.wall_inset_m "
        "to width_m - wall_inset_m)",
        x_lo, x_hi);
    const std::string y_region = fmt::format(
        "the free region [{:.6g}, {:.6g}] m of the robots' centres (workspace.wall_inset_m "
        "to height_m - wall_inset_m)",
        y_lo, y_hi);
    if (r.grid_x0_m < lo)
      bad(key({"robots.grid_x0_m"}),
          fmt::format("row 1 of the grid starts at x = {} m, outside {}", r.grid_x0_m, x_region));
    if (x_end > w.width_m - lo)
      bad(key({"robots.grid_x0_m", "robots.grid_pitch_m", "robots.grid_columns", "robots.count"}),
          fmt::format("row 1 of the grid ({} robots, grid_x0_m + {} x grid_pitch_m) reaches x = {:.6g} m, beyond {}",
                      cols, cols - 1, x_end, x_region));
    if (r.grid_y0_m < lo)
      bad(key({"robots.grid_y0_m"}),
          fmt::format("row 1 of the grid lies at y = {} m, outside {}", r.grid_y0_m, y_region));
    if (y_end > w.height_m - lo)
      bad(key({"robots.grid_y0_m", "robots.grid_pitch_m", "robots.grid_columns", "robots.count"}),
          fmt::format("row {} of the grid (the last: {} robots in rows of grid_columns = {}, grid_y0_m + {} x "
                      "grid_pitch_m) reaches y = {:.6g} m, beyond {}",
                      rows, r.count, r.grid_columns, rows - 1, y_end, y_region));
  } else {
    if (r.count > kMaxRandomLayoutRobots)
      bad("robots.count", fmt::format("{} robots in a random layout: at most {} (each robot is placed by rejection "
                                      "against all placed ones, O(n^2)); use layout = \"grid\" for more",
                                      r.count, kMaxRandomLayoutRobots));
    const double bw = r.box_x1_m - r.box_x0_m, bh = r.box_y1_m - r.box_y0_m;
    if (bw < 2 * r.radius_m || bh < 2 * r.radius_m)
      bad("robots.box_x1_m",
          fmt::format("the random box is {} x {} m, smaller than one robot (diameter {} m)", bw, bh, 2 * r.radius_m));
    if (r.box_x0_m < x_lo - 1e-9 || r.box_x1_m > x_hi + 1e-9 || r.box_y0_m < y_lo - 1e-9 || r.box_y1_m > y_hi + 1e-9)
      bad("robots.box_x0_m", fmt::format("the random box [{}, {}] x [{}, {}] m is not inside the free region "
                                         "[{}, {}] x [{}, {}] m",
                                         r.box_x0_m, r.box_x1_m, r.box_y0_m, r.box_y1_m, x_lo, x_hi, y_lo, y_hi));
    // Random sequential placement jams at 54.7 % of the area covered; this bound (47 %, count * (2r)^2
    // <= 0.6 * area) leaves it room to finish.
    if (r.count * 4 * r.radius_m * r.radius_m > 0.6 * bw * bh)
      bad("robots.count",
          fmt::format("{} robots of radius {} m do not fit in the {} x {} m random box: random "
                      "placement needs count * (2 r)^2 <= 0.6 * box area, at most {:.0f} robots",
                      r.count, r.radius_m, bw, bh, std::floor(0.6 * bw * bh / (4 * r.radius_m * r.radius_m))));
  }
  const auto& o = s.object;
  if (o.kind == ObjectKind::rectangle && (o.x_m < x_lo || o.x_m > x_hi || o.y_m < y_lo || o.y_m > y_hi))
    bad("object.x_m", fmt::format("the object's centre ({}, {}) m is outside the free region [{}, {}] x [{}, {}] m "
                                  "(Box2D would start it inside a wall)",
                                  o.x_m, o.y_m, x_lo, x_hi, y_lo, y_hi));
  if (o.kind == ObjectKind::door &&
      (o.pivot_x_m < 0 || o.pivot_x_m > w.width_m || o.pivot_y_m < 0 || o.pivot_y_m > w.height_m))
    bad("object.pivot_x_m", fmt::format("the door's pivot ({}, {}) m is outside the workspace [0, {}] x [0, {}] m",
                                        o.pivot_x_m, o.pivot_y_m, w.width_m, w.height_m));
  if (o.kind != ObjectKind::none && o.length_m > std::hypot(free_w, free_h))
    bad("object.length_m",
        fmt::format("{} m is longer than the free region's diagonal ({} m)", o.length_m, std::hypot(free_w, free_h)));
}

void validate(const Scenario& s, const std::string& source, const Origins& origins) {
  // The message names the line of the field's key where the input set it.
  auto bad = [&](const std::string& field, const std::string& msg) {
    if (const Origin* o = origins.find(field)) input_error(o->source, o->line, field, msg);
    input_error(source, 0, field, msg);
  };
  const auto& w = s.workspace;
  if (2 * w.wall_inset_m >= std::min(w.width_m, w.height_m))
    bad("workspace.wall_inset_m", "walls leave no free region");
  const auto& c = s.controller;
  if (c.hysteresis.var_min_m2 > c.hysteresis.var_max_m2)
    bad("controller.hysteresis.var_min_m2", "must not exceed var_max_m2");
  if (c.targets_rad.empty()) bad("controller.targets_rad", "needs at least one target");
  if (c.line_a == 0.0 && c.line_b == 0.0) bad("controller.line_a", "line_a and line_b cannot both be 0");
  if (c.torque_law != "paper" && c.torque_law != "original")
    bad("controller.torque_law", "expected \"paper\" or \"original\", found \"" + c.torque_law + "\"");
  if (c.orientation_law != "eq6" && c.orientation_law != "fixed-point")
    bad("controller.orientation_law", "expected \"eq6\" or \"fixed-point\", found \"" + c.orientation_law + "\"");
  if (c.line_law != "paper" && c.line_law != "original")
    bad("controller.line_law", "expected \"paper\" or \"original\", found \"" + c.line_law + "\"");
  validate_bodies(s, origins, bad);
  const auto& rig = s.rig;
  const std::size_t nl = rig.light_x_m.size();
  if (nl != rig.light_y_m.size() || nl != rig.light_z_m.size() || (nl != 0 && nl != 8))
    bad("rig.light_x_m", "light_x_m, light_y_m and light_z_m must all be empty or all hold 8 values (N..NW)");
  for (double m : s.kilobot.program_masks)
    if (m != std::floor(m) || m < 0 || m > 255)
      bad("kilobot.program_masks", fmt::format("{} is not a light mask (an integer 0..255)", m));
  if (s.run.duration_s / s.physics.dt_s > 1e9)
    bad("run.duration_s",
        fmt::format("{} s at {} s per step is more than 1e9 steps", s.run.duration_s, s.physics.dt_s));
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides) {
  Scenario s;
  Origins origins;
  apply(parse_toml_text(text, source), source, s, origins);
  for (const auto& o : overrides) {
    auto eq = o.find('=');
    std::string src = "--set " + o;
    if (eq == std::string::npos || eq == 0) throw Error(src + ": expected KEY=VALUE");
    std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    toml::table doc;
    try {
      doc = toml::parse(key + " = " + value, src);
    } catch (const toml::parse_error&) {
      doc = parse_toml_text(key + " = " + toml_string(value), src);  // a bare word is a string
    }
    apply(doc, src, s, origins);
  }
  validate(s, source, origins);
  return s;
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_text_file(path);
  // An empty file is most likely a truncated one: do not run the defaults in its name.
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(path + ": empty file (no settings at all; a truncated or unsaved scenario?)");
  return load_scenario_text(text, path, overrides);
}

Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides) {
  for (const auto& b : builtin_scenarios())
    if (name_or_path == b.name) return load_scenario_text(b.toml, std::string("builtin:") + b.name, overrides);
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".toml") == std::string::npos) {
    std::string names;
    for (const auto& b : builtin_scenarios()) names += std::string(names.empty() ? "" : ", ") + b.name;
    throw Error(fmt::format("unknown scenario '{}': not a built-in ({}) and not a .toml path", name_or_path, names));
  }
  return load_scenario_file(name_or_path, overrides);
}

std::string to_toml(const Scenario& s) {
  Writer w;
  w.out << "# globalswarm scenario (fully resolved). Units are in the key names; angles in radians,\n"
           "# counter-clockwise from +x; the world frame is y up.\n";
  visit_fields(w, const_cast<Scenario&>(s));
  return w.out.str();
}

const char* to_string(ControllerType t) {
  for (auto& [e, n] : kController.names)
    if (e == t) return n;
  return "?";
}

}  // namespace gs
