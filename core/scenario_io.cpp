// SPDX-License-Identifier: MIT
// Scenario <-> TOML. Every field is listed once, in visit_fields(); a reader, a writer and the
// check of what a scenario reads walk that one list, so a field cannot be readable but not
// written, written with another unit, or read by the task without being written.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <initializer_list>
#include <limits>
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
       fmt::format("a scenario needs at least one robot, and at most {} (core/input_limits.h: Box2D keeps every "
                   "body and contact in memory and a larger swarm does not finish in useful time); refused before "
                   "anything is allocated",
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
  /// Values that were accepted once and are refused now, with what to use instead.
  std::vector<std::pair<const char*, const char*>> removed = {};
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
const EnumNames<ControllerType> kController{
    {{ControllerType::mean, "mean"},
     {ControllerType::torque, "torque"},
     {ControllerType::orientation, "orientation"},
     {ControllerType::translation, "translation"},
     {ControllerType::line, "line"},
     {ControllerType::pose_naive, "pose-naive"},
     {ControllerType::pose, "pose"}},
    {{"pose-prev",
      "\"pose-prev\" was removed: it was the schedule of the page behind the data of Fig. 8 (orientation "
      "control toward approach_theta_rad until the object passed half-way to the goal in x, then toward the goal "
      "angle), used by no scenario or figure. Use type = \"pose\" (Alg. 2, pose control by line following), or "
      "\"orientation\" with targets_rad for a schedule of angles"}}};
const EnumNames<CornerRule> kCorner{
    {{CornerRule::fixed, "fixed"}, {CornerRule::by_target, "by-target"}, {CornerRule::behind, "behind"}}};
const EnumNames<TorqueLaw> kTorqueLaw{{{TorqueLaw::paper, "paper"}, {TorqueLaw::original, "original"}}};
const EnumNames<OrientationLaw> kOrientationLaw{
    {{OrientationLaw::eq6, "eq6"}, {OrientationLaw::fixed_point, "fixed-point"}}};
const EnumNames<LineLaw> kLineLaw{{{LineLaw::paper, "paper"}, {LineLaw::original, "original"}}};

// The flat [controller] keys of files written before each controller type had its own table
// (every run folder's scenario.toml, figure overrides, sweep files). An old key is read into
// every table that has the setting, so that whichever type is active, or chosen later by
// --set controller.type=..., sees it. docs/scenarios.md prints this table.
struct OldKey {
  const char* old_key;  ///< under [controller]
  const char* table;    ///< "controller.<type>"
  const char* key;      ///< its name there
};
const std::vector<OldKey>& old_keys() {
  static const std::vector<OldKey> k = {
      {"goal_x_m", "controller.mean", "goal_x_m"},
      {"goal_y_m", "controller.mean", "goal_y_m"},
      {"C", "controller.torque", "C"},
      {"torque_law", "controller.torque", "law"},
      {"orientation_law", "controller.orientation", "law"},
      {"k_orient_m_per_rad", "controller.orientation", "k_orient_m_per_rad"},
      {"k_orient_m_per_rad", "controller.pose", "k_orient_m_per_rad"},
      {"k_orient_m_per_rad", "controller.pose-naive", "k_orient_m_per_rad"},
      {"orient_clamp_m", "controller.orientation", "orient_clamp_m"},
      {"orient_clamp_m", "controller.pose", "orient_clamp_m"},
      {"orient_clamp_m", "controller.pose-naive", "orient_clamp_m"},
      {"fixed_point_along_m", "controller.orientation", "fixed_point_along_m"},
      {"fixed_point_across_m", "controller.orientation", "fixed_point_across_m"},
      {"targets_rad", "controller.orientation", "targets_rad"},
      {"target_every_steps", "controller.orientation", "target_every_steps"},
      {"reached_tol_rad", "controller.orientation", "reached_tol_rad"},
      {"park_when_reached", "controller.orientation", "park_when_reached"},
      {"park_x_m", "controller.orientation", "park_x_m"},
      {"park_y_m", "controller.orientation", "park_y_m"},
      {"park_alt_x_m", "controller.orientation", "park_alt_x_m"},
      {"park_alt_y_m", "controller.orientation", "park_alt_y_m"},
      {"k_tau_m_per_rad", "controller.translation", "k_tau_m_per_rad"},
      {"k_tau_m_per_rad", "controller.pose", "k_tau_m_per_rad"},
      {"k_tau_m_per_rad", "controller.pose-naive", "k_tau_m_per_rad"},
      {"k_tau_clamp_m", "controller.translation", "k_tau_clamp_m"},
      {"k_tau_clamp_m", "controller.pose", "k_tau_clamp_m"},
      {"k_tau_clamp_m", "controller.pose-naive", "k_tau_clamp_m"},
      {"goal_theta_rad", "controller.translation", "goal_theta_rad"},
      {"push_dir_rad", "controller.translation", "push_dir_rad"},
      {"line_a", "controller.line", "a"},
      {"line_b", "controller.line", "b"},
      {"line_c", "controller.line", "c"},
      {"line_law", "controller.line", "law"},
      {"k_line", "controller.line", "k_line"},
      {"k_line_tau_m_per_rad", "controller.line", "k_tau_m_per_rad"},
      {"line_clamp_m", "controller.line", "clamp_m"},
      {"approach_theta_rad", "controller.line", "approach_theta_rad"},
      {"approach_tol_m", "controller.line", "approach_tol_m"},
      {"pose_x_m", "controller.pose", "x_m"},
      {"pose_x_m", "controller.pose-naive", "x_m"},
      {"pose_y_m", "controller.pose", "y_m"},
      {"pose_y_m", "controller.pose-naive", "y_m"},
      {"pose_theta_rad", "controller.pose", "theta_rad"},
      {"pose_theta_rad", "controller.pose-naive", "theta_rad"},
      {"alg2_C_m", "controller.pose", "C_m"},
      {"alg2_orient_enter_rad", "controller.pose", "orient_enter_rad"},
      {"alg2_orient_exit_rad", "controller.pose", "orient_exit_rad"},
      {"T_x_m", "controller.pose-naive", "T_x_m"},
      {"T_y_m", "controller.pose-naive", "T_y_m"},
      {"T_theta_rad", "controller.pose", "T_theta_rad"},
      {"T_theta_rad", "controller.pose-naive", "T_theta_rad"},
      {"stop_radius_m", "controller.pose", "stop_radius_m"},
      {"stop_radius_m", "controller.pose-naive", "stop_radius_m"},
  };
  return k;
}

// "controller.<type>.<key>" -> the old [controller] key read into it, if any.
const std::map<std::string, std::string>& old_key_of() {
  static const std::map<std::string, std::string> m = [] {
    std::map<std::string, std::string> r;
    for (const auto& k : old_keys()) r[std::string(k.table) + "." + k.key] = k.old_key;
    return r;
  }();
  return m;
}

// The one list of fields. V provides section(name, comment), when(read) and one function per
// field type: num, integer, u64, boolean, str, list, enumeration. when(read) says whether the
// fields after it (until the next when() or section()) are read by this scenario, as far as its
// values say so far: the writer and the warnings evaluate it on the finished scenario.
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

  const bool lights = s.physics.input == RobotInput::lights;
  v.section("noise", "force mode only (lights mode: kilobot.heading_noise_rad)");
  v.when(!lights);
  v.num("brownian_force_N", s.noise.brownian_force_N, "N, per robot per step; 0 = off", 0.0, 1e6);

  auto& rd = s.run;
  v.section("run", "");
  v.num("duration_s", rd.duration_s, "s of simulated time", 0.0, 1e7);
  v.u64("seed", rd.seed, "random seed (layout, noise)");
  v.integer("log_every", rd.log_every, "steps between trajectory.csv rows", 1, 1000000);
  v.integer("robots_every", rd.robots_every, "steps between robots.csv frames", 1, 1000000);

  // Every table of a controller type is read whatever the type; v.when() marks what the active
  // one reads (the writer prints only that, and a setting read but not used gets a warning).
  auto& c = s.controller;
  const ControllerType t = c.type;
  v.section("controller", "the task law of `type` (its table below), then PD control of the swarm mean (eq. 4)");
  v.enumeration("type", c.type, kController, "");
  v.num("kp_N_per_m", c.kp_N_per_m, "N/m, eq. (4)", 0.0, 1e6);
  v.num("kd_N_s_per_m", c.kd_N_s_per_m, "N s/m, eq. (4)", 0.0, 1e6);

  auto& mean = c.mean;
  v.section("controller.mean", "steer the swarm mean to a fixed goal");
  v.when(t == ControllerType::mean);
  v.num("goal_x_m", mean.goal_x_m, "m", -kInf, kInf);
  v.num("goal_y_m", mean.goal_y_m, "m", -kInf, kInf);

  auto& tq = c.torque;
  v.section("controller.torque", "eq. (5): push a hinged door at C L from its pivot");
  v.when(t == ControllerType::torque);
  v.num("C", tq.C, "fraction of the door length L, from the pivot", 0.0, 2.0);
  v.enumeration("law", tq.law, kTorqueLaw, "\"paper\" (eq. 5) or \"original\"");

  auto& ori = c.orientation;
  const bool orient = t == ControllerType::orientation;
  v.section("controller.orientation", "eq. (6): turn a free object to a schedule of target angles");
  v.when(orient);
  v.enumeration("law", ori.law, kOrientationLaw, "\"eq6\" or \"fixed-point\" (the bang-bang law of Fig. 3's data)");
  v.when(orient && ori.law == OrientationLaw::eq6);
  v.num("k_orient_m_per_rad", ori.k_orient_m_per_rad, "m/rad, eq. (6)", 0.0, 1e6);
  v.num("orient_clamp_m", ori.orient_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.when(orient && ori.law == OrientationLaw::fixed_point);
  v.num("fixed_point_along_m", ori.fixed_point_along_m, "m", 0.0, 1e6);
  v.num("fixed_point_across_m", ori.fixed_point_across_m, "m", 0.0, 1e6);
  v.when(orient);
  v.list("targets_rad", ori.targets_rad, "rad, major-axis targets, cycled");
  v.integer("target_every_steps", ori.target_every_steps, "steps; 0 = keep the first target", 0, 100000000);
  v.boolean("park_when_reached", ori.park_when_reached, "latch reached, park the swarm");
  v.when(orient && ori.park_when_reached);
  v.num("reached_tol_rad", ori.reached_tol_rad, "rad", 0.0, 3.2);
  v.num("park_x_m", ori.park_x_m, "m", -kInf, kInf);
  v.num("park_y_m", ori.park_y_m, "m", -kInf, kInf);
  v.num("park_alt_x_m", ori.park_alt_x_m, "m, park point for targets >= 90 deg", -kInf, kInf);
  v.num("park_alt_y_m", ori.park_alt_y_m, "m", -kInf, kInf);

  auto& tr = c.translation;
  v.section("controller.translation", "eq. (7): straight translation while regulating the orientation");
  v.when(t == ControllerType::translation);
  v.num("k_tau_m_per_rad", tr.k_tau_m_per_rad, "m/rad, eq. (7)", 0.0, 1e6);
  v.num("k_tau_clamp_m", tr.k_tau_clamp_m, "m, eq. (7) offset clamp; 0 = none", 0.0, 1e6);
  v.num("goal_theta_rad", tr.goal_theta_rad, "rad, target major-axis angle", -100.0, 100.0);
  v.num("push_dir_rad", tr.push_dir_rad, "rad, push direction", -100.0, 100.0);

  auto& ln = c.line;
  const bool line = t == ControllerType::line;
  v.section("controller.line", "eqs. (8)-(9): line following with perpendicular orientation");
  v.when(line);
  v.num("a", ln.a, "line a x + b y + c = 0", -1e6, 1e6);
  v.num("b", ln.b, "", -1e6, 1e6);
  v.num("c", ln.c, "m", -1e9, 1e9);
  v.enumeration("law", ln.law, kLineLaw, "\"paper\" (eq. 9) or \"original\" (Fig. 5's data)");
  v.num("k_line", ln.k_line, "K_p of eq. (9)", -1e6, 1e6);
  v.num("k_tau_m_per_rad", ln.k_tau_m_per_rad, "m/rad, K_tau of eq. (9)", 0.0, 1e6);
  v.when(line && ln.law == LineLaw::original);
  v.num("clamp_m", ln.clamp_m, "m", 0.0, 1e6);
  v.num("approach_theta_rad", ln.approach_theta_rad, "rad, target angle until near the line", -100.0, 100.0);
  v.num("approach_tol_m", ln.approach_tol_m, "m, near the line (infinity norm)", 0.0, 1e6);

  auto& ps = c.pose;
  const bool alg2 = t == ControllerType::pose;
  v.section("controller.pose", "Alg. 2: pose control by line following");
  v.when(alg2);
  v.num("x_m", ps.x_m, "m, goal pose", -kInf, kInf);
  v.num("y_m", ps.y_m, "m", -kInf, kInf);
  v.num("theta_rad", ps.theta_rad, "rad, goal major-axis angle", -100.0, 100.0);
  v.num("C_m", ps.C_m, "m, switch to the final line when d < C (C < 1)", 0.0, 1e6);
  v.num("orient_enter_rad", ps.orient_enter_rad, "rad, turn in place above this axis error", 0.0, 1.5707963267948966);
  v.num("orient_exit_rad", ps.orient_exit_rad, "rad, stop turning below this axis error", 0.0, 1.5707963267948966);
  v.num("k_orient_m_per_rad", ps.k_orient_m_per_rad, "m/rad, eq. (6) (turning in place)", 0.0, 1e6);
  v.num("orient_clamp_m", ps.orient_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("k_tau_m_per_rad", ps.k_tau_m_per_rad, "m/rad, eq. (7) (the pushes)", 0.0, 1e6);
  v.num("k_tau_clamp_m", ps.k_tau_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("stop_radius_m", ps.stop_radius_m, "m, done near the goal (per axis); 0 = never", 0.0, 1e6);
  v.when(alg2 && ps.stop_radius_m > 0);
  v.num("T_theta_rad", ps.T_theta_rad, "rad, done only with the axis this near the goal angle", 0.0, 3.2);

  auto& pn = c.pose_naive;
  v.section("controller.pose-naive", "Alg. 1: naive pose control by pushes along the goal's axes");
  v.when(t == ControllerType::pose_naive);
  v.num("x_m", pn.x_m, "m, goal pose", -kInf, kInf);
  v.num("y_m", pn.y_m, "m", -kInf, kInf);
  v.num("theta_rad", pn.theta_rad, "rad, goal major-axis angle", -100.0, 100.0);
  v.num("T_x_m", pn.T_x_m, "m, Alg. 1 threshold along the goal's axis", 0.0, 1e6);
  v.num("T_y_m", pn.T_y_m, "m, across it", 0.0, 1e6);
  v.num("T_theta_rad", pn.T_theta_rad, "rad, on the angle", 0.0, 3.2);
  v.num("k_orient_m_per_rad", pn.k_orient_m_per_rad, "m/rad, eq. (6) (the orient stage)", 0.0, 1e6);
  v.num("orient_clamp_m", pn.orient_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("k_tau_m_per_rad", pn.k_tau_m_per_rad, "m/rad, eq. (7) (the translate stages)", 0.0, 1e6);
  v.num("k_tau_clamp_m", pn.k_tau_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("stop_radius_m", pn.stop_radius_m, "m, force off near the goal (per axis); 0 = never", 0.0, 1e6);

  auto& h = c.hysteresis;
  v.section("controller.hysteresis", "variance control: regather in a corner");
  v.boolean("enabled", h.enabled, "");
  v.when(h.enabled);
  v.num("var_max_m2", h.var_max_m2, "m^2, enter when either variance exceeds", 0.0, 1e9);
  v.num("var_min_m2", h.var_min_m2, "m^2, leave when both are below", 0.0, 1e9);
  v.num("reach_trigger_m", h.reach_trigger_m, "m, enter when the mean reaches its goal; 0 = off", 0.0, 1e6);
  v.enumeration("corner_rule", h.corner_rule, kCorner,
                "\"fixed\", \"by-target\" or \"behind\" (the workspace corner behind the push)");
  // Alg. 2 states a push direction on every step, so "behind" never falls back to the corner.
  v.when(h.enabled && !(alg2 && h.corner_rule == CornerRule::behind));
  v.num("corner_x_m", h.corner_x_m, "m", -kInf, kInf);
  v.num("corner_y_m", h.corner_y_m, "m", -kInf, kInf);
  v.when(h.enabled && h.corner_rule == CornerRule::by_target);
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
  v.section("kilobot", "kilobot model (lights mode); the choice of lights also drives the rig (validate)");
  v.when(lights);
  v.num("speed_mps", kb.speed_mps, "m/s, terminal speed toward the lit lights", 1e-6, 100.0);
  v.num("response_time_s", kb.response_time_s, "s, first-order time constant (damping 1/tau)", 1e-3, 1e4);
  v.num("heading_noise_rad", kb.heading_noise_rad, "rad, sd per robot per step", 0.0, 3.2);
  v.when(true);
  v.enumeration("light_choice", kb.light_choice, kLightChoice, "\"nearest\" or \"share\"");
  v.when(kb.light_choice == LightChoice::share);
  v.num("share_period_s", kb.share_period_s, "s, period of time sharing (share)", 1e-3, 1e4);
  v.when(lights);
  v.list("program_masks", kb.program_masks, "light masks 0..255 lit in turn (replaces the controller); [] = off");
  v.when(lights && !kb.program_masks.empty());
  v.num("program_period_s", kb.program_period_s, "s per program mask", 1e-3, 1e6);

  v.section("calibration", "");
  v.str("file", s.calibration_file, "calibration loaded with --calibration (provenance)");
}

// ---- writer ----
struct Writer {
  TomlKeys keys = TomlKeys::read;
  std::ostringstream out;
  std::string header;  // the section's header, printed before its first written field
  bool read = true;
  void section(const char* name, const char* comment) {
    header = fmt::format("\n[{}]{}\n", name, *comment ? std::string("  # ") + comment : "");
    read = true;
  }
  void when(bool r) { read = r; }
  void line(const char* key, const std::string& value, const std::string& comment) {
    if (!read && keys == TomlKeys::read) return;
    out << header;
    header.clear();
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

// Which keys the finished scenario reads: "section.key" -> read.
struct Usage {
  std::map<std::string, bool> read_by_key;
  std::string sec;
  bool read = true;
  void section(const char* name, const char*) {
    sec = name;
    read = true;
  }
  void when(bool r) { read = r; }
  void mark(const char* k) { read_by_key[sec + "." + k] = read; }
  void num(const char* k, double&, const char*, double, double) { mark(k); }
  void integer(const char* k, int&, const char*, long, long) { mark(k); }
  void u64(const char* k, unsigned long long&, const char*) { mark(k); }
  void boolean(const char* k, bool&, const char*) { mark(k); }
  void str(const char* k, std::string&, const char*) { mark(k); }
  void list(const char* k, std::vector<double>&, const char*) { mark(k); }
  template <class E>
  void enumeration(const char* k, E&, const EnumNames<E>&, const char*) {
    mark(k);
  }
  bool reads(const std::string& key) const {
    auto it = read_by_key.find(key);
    return it == read_by_key.end() || it->second;
  }
};

// Where each field was last set ("robots.count" -> its file or --set override, and line), so
// that validation, which sees only the finished Scenario, can name the line too.
struct Origin {
  std::string source;
  long line = 0;
  long order = 0;     // fields set later (overrides come after the file) have a larger order
  std::string label;  // the key as written: the field, or the old [controller] key it came from
  bool old_key = false;
};
// An old flat [controller] key that one input used, and the current keys it was read into.
struct OldKeyUse {
  std::string source;
  long line = 0;
  std::string old_key;  // "controller.C"
  std::vector<std::string> now;
};
struct Origins {
  std::map<std::string, Origin> of;
  std::vector<OldKeyUse> old_keys;
  long next = 0;
  void set(const std::string& field, const std::string& source, long line, const std::string& label, bool old) {
    of[field] = {source, line, ++next, label, old};
  }
  const Origin* find(const std::string& field) const {
    auto it = of.find(field);
    return it == of.end() ? nullptr : &it->second;
  }
  void used_old_key(const std::string& source, long line, const std::string& old_key, const std::string& now) {
    for (auto& u : old_keys)
      if (u.source == source && u.old_key == old_key) {
        u.now.push_back(now);
        return;
      }
    old_keys.push_back({source, line, old_key, {now}});
  }
};

// ---- reader ----
struct Reader {
  Reader(const toml::table& doc, const std::string& src, Origins& o) : root(doc), source(src), origins(o) {}
  const toml::table& root;
  std::string source;
  Origins& origins;
  std::string sec;
  const toml::table* table = nullptr;
  const toml::table* controller = nullptr;  // [controller], where old flat keys live
  std::set<std::string> known;              // "section.key" and section names
  std::string label;                        // the key being read, as written (messages)

  std::string why() const {
    auto it = range_reasons().find(label);
    return it == range_reasons().end() ? std::string() : ": " + it->second;
  }
  long line_of(const toml::node& n) const { return static_cast<long>(n.source().begin.line); }
  [[noreturn]] void fail(const toml::node& n, const std::string& msg) const {
    input_error(source, line_of(n), label, msg);
  }

  void section(const char* name, const char*) {
    sec = name;
    known.insert(sec);
    table = nullptr;
    const toml::node* n = root.at_path(name).node();
    if (n) {
      table = n->as_table();
      if (!table) input_error(source, line_of(*n), sec, "expected a table [" + sec + "]");
    }
    if (sec == "controller") {
      controller = table;
      for (const auto& k : old_keys()) known.insert(std::string("controller.") + k.old_key);
    }
  }
  void when(bool) {}
  // The value of `key` in this section: its own, or the old flat [controller] key read into it.
  const toml::node* get(const char* key) {
    const std::string field = sec + "." + key;
    known.insert(field);
    label = field;
    const toml::node* n = table ? table->get(key) : nullptr;
    if (auto it = old_key_of().find(field); it != old_key_of().end() && controller) {
      if (const toml::node* old = controller->get(it->second)) {
        const std::string old_label = "controller." + it->second;
        if (n)
          input_error(source, line_of(*n), field,
                      fmt::format("also set by the old key {} (line {}); keep one of them", old_label, line_of(*old)));
        n = old;
        label = old_label;
        origins.used_old_key(source, line_of(*n), old_label, field);
      }
    }
    if (n) origins.set(field, source, line_of(*n), label, label != field);
    return n;
  }
  void num(const char* k, double& x, const char*, double lo, double hi) {
    auto* n = get(k);
    if (!n) return;
    double v;
    if (auto f = n->as_floating_point()) v = f->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else fail(*n, fmt::format("expected a number, found {}", type_name(*n)));
    if (!std::isfinite(v)) fail(*n, "must be finite (found nan or inf)");
    if (v < lo || v > hi) fail(*n, fmt::format("{} is out of range [{}, {}]{}", toml_double(v), lo, hi, why()));
    x = v;
  }
  void integer(const char* k, int& x, const char*, long lo, long hi) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, fmt::format("expected an integer, found {}", type_name(*n)));
    long long v = i->get();
    if (v < lo || v > hi) fail(*n, fmt::format("{} is out of range [{}, {}]{}", v, lo, hi, why()));
    x = static_cast<int>(v);
  }
  void u64(const char* k, unsigned long long& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, fmt::format("expected an integer, found {}", type_name(*n)));
    if (i->get() < 0) fail(*n, "must not be negative");
    x = static_cast<unsigned long long>(i->get());
  }
  void boolean(const char* k, bool& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto b = n->as_boolean();
    if (!b) fail(*n, fmt::format("expected true or false, found {}", type_name(*n)));
    x = b->get();
  }
  void str(const char* k, std::string& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto s = n->as_string();
    if (!s) fail(*n, fmt::format("expected a string, found {}", type_name(*n)));
    x = s->get();
  }
  void list(const char* k, std::vector<double>& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto a = n->as_array();
    if (!a) fail(*n, fmt::format("expected an array of numbers, found {}", type_name(*n)));
    std::vector<double> out;
    for (auto& e : *a) {
      double v;
      if (auto f = e.as_floating_point()) v = f->get();
      else if (auto i = e.as_integer()) v = static_cast<double>(i->get());
      else fail(e, "expected an array of numbers");
      if (!std::isfinite(v)) fail(e, "must be finite (found nan or inf)");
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
    if (!s) fail(*n, "expected one of " + allowed);
    for (auto& [e, nm] : names.names)
      if (s->get() == nm) {
        x = e;
        return;
      }
    for (auto& [nm, instead] : names.removed)
      if (s->get() == nm) fail(*n, instead);
    fail(*n, "unknown value \"" + s->get() + "\"; expected one of " + allowed);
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
  Reader r{doc, source, origins};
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
  const double disc_m2 = std::numbers::pi * r.radius_m * r.radius_m;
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
  // The message names the line of the field's key where the input set it, and the key as written.
  auto bad = [&](const std::string& field, const std::string& msg) {
    if (const Origin* o = origins.find(field)) input_error(o->source, o->line, o->label, msg);
    input_error(source, 0, field, msg);
  };
  const auto& w = s.workspace;
  if (2 * w.wall_inset_m >= std::min(w.width_m, w.height_m))
    bad("workspace.wall_inset_m", "walls leave no free region");
  const auto& c = s.controller;
  if (c.hysteresis.var_min_m2 > c.hysteresis.var_max_m2)
    bad("controller.hysteresis.var_min_m2", "must not exceed var_max_m2");
  if (c.orientation.targets_rad.empty()) bad("controller.orientation.targets_rad", "needs at least one target");
  if (c.line.a == 0.0 && c.line.b == 0.0) bad("controller.line.a", "a and b cannot both be 0");
  validate_bodies(s, origins, bad);
  const auto& rig = s.rig;
  const std::size_t nl = rig.light_x_m.size();
  if (nl != rig.light_y_m.size() || nl != rig.light_z_m.size() || (nl != 0 && nl != 8))
    bad("rig.light_x_m", "light_x_m, light_y_m and light_z_m must all be empty or all hold 8 values (N..NW)");
  for (double m : s.kilobot.program_masks)
    if (m != std::floor(m) || m < 0 || m > 255)
      bad("kilobot.program_masks", fmt::format("{} is not a light mask (an integer 0..255)", m));
  static_assert(kMaxSteps == 1e9, "the message below states the limit");
  if (s.run.duration_s / s.physics.dt_s > kMaxSteps)
    bad("run.duration_s",
        fmt::format("{} s at {} s per step is more than 1e9 steps", s.run.duration_s, s.physics.dt_s));
}

// ---- warnings ----
// After the file and the overrides: an old key that the scenario reads gets a line naming its new
// key; every setting an input gave that the finished scenario does not read (another type's
// table, [kilobot] motion in force mode, noise in lights mode, hysteresis settings while it is
// off, old keys of other types) is summed up in one line per input. A fully resolved file from
// before the controller tables lists all 40 old keys: it gets one line per key its controller
// reads and one line for the rest.
std::vector<ScenarioWarning> warnings_of(const Scenario& s, const Origins& origins,
                                         const std::vector<std::string>& sources) {
  Usage u;
  visit_fields(u, const_cast<Scenario&>(s));
  struct Input {
    std::vector<ScenarioWarning> lines;                // one per key
    std::vector<std::pair<long, std::string>> unread;  // (line, key as written)
    bool old_keys = false;
  };
  std::map<std::string, Input> by_source;
  for (const auto& use : origins.old_keys) {
    Input& in = by_source[use.source];
    in.old_keys = true;
    const std::string* now = nullptr;
    for (const auto& k : use.now)
      if (!now && u.reads(k)) now = &k;
    if (!now) {
      in.unread.push_back({use.line, use.old_key});
      continue;
    }
    std::string also;
    for (const auto& k : use.now)
      if (&k != now) also += (also.empty() ? "" : ", ") + k;
    in.lines.push_back({use.source, use.line, use.old_key,
                        fmt::format("an old key, read as {}{}", *now, also.empty() ? "" : " (and into " + also + ")")});
  }
  for (const auto& [key, o] : origins.of)
    if (!o.old_key && !u.reads(key)) by_source[o.source].unread.push_back({o.line, key});
  const auto& h = s.controller.hysteresis;
  if (h.enabled && h.corner_rule == CornerRule::behind && s.controller.type != ControllerType::pose)
    if (const Origin* o = origins.find("controller.hysteresis.corner_rule"))
      by_source[o->source].lines.push_back(
          {o->source, o->line, o->label,
           fmt::format("\"behind\" needs the push direction that only the pose controller (Alg. 2) states; a \"{}\" "
                       "controller regathers at corner_x_m, corner_y_m, as with \"fixed\"",
                       to_string(s.controller.type))});

  // Per input, in the order they were applied: its lines in file order, then one line for what
  // it set that the scenario does not read.
  const std::string context =
      fmt::format("controller.type = \"{}\", physics.input = \"{}\"", to_string(s.controller.type),
                  s.physics.input == RobotInput::lights ? "lights" : "force");
  std::vector<ScenarioWarning> w;
  for (const auto& src : sources) {
    auto it = by_source.find(src);
    if (it == by_source.end()) continue;
    Input& in = it->second;
    const bool is_set = src.rfind("--set ", 0) == 0;  // an override is one line: no line numbers
    std::stable_sort(in.lines.begin(), in.lines.end(), [](const auto& a, const auto& b) { return a.line < b.line; });
    for (auto& x : in.lines) {
      if (is_set) x.line = 0;
      w.push_back(std::move(x));
    }
    auto& keys = in.unread;
    if (keys.empty()) continue;
    std::sort(keys.begin(), keys.end());
    std::string hint;
    if (in.old_keys && !is_set && src.rfind("builtin:", 0) != 0)
      hint = fmt::format("; `globalswarm scenarios --show {}` prints it with the current keys", src);
    if (keys.size() == 1) {
      w.push_back({src, is_set ? 0 : keys[0].first, keys[0].second,
                   fmt::format("not read by this scenario ({}), ignored{}", context, hint)});
      continue;
    }
    constexpr std::size_t kListed = 6;
    std::string list;
    for (std::size_t i = 0; i < keys.size() && i < kListed; ++i) list += (i ? ", " : "") + keys[i].second;
    if (keys.size() > kListed) list += fmt::format(" and {} more", keys.size() - kListed);
    w.push_back(
        {src, 0, "",
         fmt::format("{} settings not read by this scenario ({}), ignored: {}{}", keys.size(), context, list, hint)});
  }
  return w;
}

void deliver(std::vector<ScenarioWarning>&& w, ScenarioWarnings* sink) {
  if (sink) {
    for (auto& x : w) sink->push_back(std::move(x));
    return;
  }
  for (const auto& x : w) fmt::print(stderr, "globalswarm: warning: {}\n", x.text());
  std::fflush(stderr);
}

}  // namespace

std::string ScenarioWarning::text() const { return input_location(source, line, field) + " " + message; }

std::optional<Pose> goal_pose(const ControllerDef& c) {
  if (c.type == ControllerType::pose) return Pose{c.pose.x_m, c.pose.y_m, c.pose.theta_rad};
  if (c.type == ControllerType::pose_naive) return Pose{c.pose_naive.x_m, c.pose_naive.y_m, c.pose_naive.theta_rad};
  return std::nullopt;
}

Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides, ScenarioWarnings* warnings) {
  Scenario s;
  Origins origins;
  std::vector<std::string> sources = {source};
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
    sources.push_back(src);
  }
  validate(s, source, origins);
  deliver(warnings_of(s, origins, sources), warnings);
  return s;
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides,
                            ScenarioWarnings* warnings) {
  const std::string text = read_text_file(path);
  // An empty file is most likely a truncated one: do not run the defaults in its name.
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(path + ": empty file (no settings at all; a truncated or unsaved scenario?)");
  return load_scenario_text(text, path, overrides, warnings);
}

Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides,
                       ScenarioWarnings* warnings) {
  for (const auto& b : builtin_scenarios())
    if (name_or_path == b.name)
      return load_scenario_text(b.toml, std::string("builtin:") + b.name, overrides, warnings);
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".toml") == std::string::npos) {
    std::string names;
    for (const auto& b : builtin_scenarios()) names += std::string(names.empty() ? "" : ", ") + b.name;
    throw Error(fmt::format("unknown scenario '{}': not a built-in ({}) and not a .toml path", name_or_path, names));
  }
  return load_scenario_file(name_or_path, overrides, warnings);
}

std::string to_toml(const Scenario& s, TomlKeys keys) {
  Writer w;
  w.keys = keys;
  w.out << "# globalswarm scenario (fully resolved"
        << (keys == TomlKeys::read ? "; only what this scenario reads" : ", every key") << "). Units are in the key\n"
        << "# names; angles in radians, counter-clockwise from +x; the world frame is y up.\n";
  visit_fields(w, const_cast<Scenario&>(s));
  return w.out.str();
}

const char* to_string(ControllerType t) {
  for (auto& [e, n] : kController.names)
    if (e == t) return n;
  return "?";
}

}  // namespace gs
