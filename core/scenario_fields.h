// SPDX-License-Identifier: MIT
// Internal to the scenario reader (scenario_io.cpp, scenario_validate.cpp, scenario_warnings.cpp):
// the one list of a Scenario's fields, visit_fields(), with each field's key, unit, range and
// whether the scenario reads it; the names of the enumerations; the old flat [controller] keys;
// and where each field was set (Origins), which validation and warnings name.
//
// Why one list: a reader, a writer and the check of what a scenario reads walk it, so a field
// cannot be readable but not written, written with another unit, or read by the task without
// being written.
#pragma once

#include <fmt/format.h>

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/input_limits.h"
#include "core/scenario.h"

namespace gs::scenario_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Why a range is what it is, appended to an out-of-range message. The project maps 1 m to one
// Box2D length unit (core/physics.cpp passes metres straight to Box2D), so Box2D's own guidance,
// stated in its units, applies to the metre values here.
inline const std::map<std::string, std::string>& range_reasons() {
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

inline const EnumNames<Layout> kLayout{{{Layout::grid, "grid"}, {Layout::random, "random"}}};
inline const EnumNames<ObjectKind> kObjectKind{
    {{ObjectKind::none, "none"}, {ObjectKind::rectangle, "rectangle"}, {ObjectKind::door, "door"}}};
inline const EnumNames<RobotDynamics> kDynamics{
    {{RobotDynamics::overdamped, "overdamped"}, {RobotDynamics::damped, "damped"}}};
inline const EnumNames<ObjectContact> kContact{{{ObjectContact::quasistatic, "quasistatic"},
                                                {ObjectContact::damped, "damped"},
                                                {ObjectContact::coulomb, "coulomb"}}};
inline const EnumNames<PositionCorrection> kCorrection{
    {{PositionCorrection::box2d, "box2d"}, {PositionCorrection::equalized, "equalized"}}};
inline const EnumNames<RobotInput> kInput{{{RobotInput::force, "force"}, {RobotInput::lights, "lights"}}};
inline const EnumNames<LightChoice> kLightChoice{{{LightChoice::nearest, "nearest"}, {LightChoice::share, "share"}}};
inline const EnumNames<ControllerType> kController{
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
inline const EnumNames<CornerRule> kCorner{
    {{CornerRule::fixed, "fixed"}, {CornerRule::by_target, "by-target"}, {CornerRule::behind, "behind"}}};
inline const EnumNames<TorqueLaw> kTorqueLaw{{{TorqueLaw::paper, "paper"}, {TorqueLaw::original, "original"}}};
inline const EnumNames<OrientationLaw> kOrientationLaw{
    {{OrientationLaw::eq6, "eq6"}, {OrientationLaw::fixed_point, "fixed-point"}}};
inline const EnumNames<LineLaw> kLineLaw{{{LineLaw::paper, "paper"}, {LineLaw::original, "original"}}};
inline const EnumNames<PoseVariant> kPoseVariant{
    {{PoseVariant::printed, "printed"}, {PoseVariant::extended, "extended"}, {PoseVariant::steered, "steered"}}};

// The flat [controller] keys of files written before each controller type had its own table
// (every run folder's scenario.toml, figure overrides, sweep files). An old key is read into
// every table that has the setting, so that whichever type is active, or chosen later by
// --set controller.type=..., sees it. docs/scenarios.md prints this table.
struct OldKey {
  const char* old_key;  ///< under [controller]
  const char* table;    ///< "controller.<type>"
  const char* key;      ///< its name there
};
inline const std::vector<OldKey>& old_keys() {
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
inline const std::map<std::string, std::string>& old_key_of() {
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
  v.when(goal_pose(s.controller).has_value());
  v.boolean("stop_when_decided", rd.stop_when_decided, "pose: stop once the goal is held (core/outcome.h)");
  v.when(true);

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
  v.enumeration("variant", ps.variant, kPoseVariant,
                "\"steered\" (steered by its push point), \"printed\" (Alg. 2 as printed) or \"extended\" (with "
                "the additions switched on below)");
  const bool ext = alg2 && ps.variant == PoseVariant::extended;
  v.when(ext);
  v.boolean("quarter_turn", ps.quarter_turn, "turn the object in place before a push far from its angle");
  v.when(ext && ps.quarter_turn);
  v.num("orient_enter_rad", ps.orient_enter_rad, "rad, turn in place above this axis error", 0.0, 1.5707963267948966);
  v.num("orient_exit_rad", ps.orient_exit_rad, "rad, stop turning below this axis error", 0.0, 1.5707963267948966);
  v.num("k_orient_m_per_rad", ps.k_orient_m_per_rad, "m/rad, eq. (6) (turning in place)", 0.0, 1e6);
  v.num("orient_clamp_m", ps.orient_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.when(alg2);
  v.num("k_tau_m_per_rad", ps.k_tau_m_per_rad, "m/rad, eq. (7) (the pushes)", 0.0, 1e6);
  v.num("k_tau_clamp_m", ps.k_tau_clamp_m, "m, 0 = none", 0.0, 1e6);
  v.num("stop_radius_m", ps.stop_radius_m, "m, done near the goal (per axis); 0 = never", 0.0, 1e6);
  v.when(alg2 && ps.stop_radius_m > 0);
  v.num("T_theta_rad", ps.T_theta_rad, "rad, done only with the axis this near the goal angle", 0.0, 3.2);
  v.when(ext && ps.stop_radius_m > 0);
  v.boolean("hold", ps.hold, "once done, back the swarm away from the object");
  v.when(ext && ps.stop_radius_m > 0 && ps.hold);
  v.num("hold_retreat_m", ps.hold_retreat_m, "m, beyond the swarm's mean, away from the object", 0.0, 1e6);
  v.when(ext);
  v.boolean("safe_line", ps.safe_line, "keep P where the object's centre clears the walls");
  v.when(ext && ps.safe_line);
  v.num("wall_margin_m", ps.wall_margin_m, "m, P's clearance from every wall", 0.0, 1e6);
  v.when(ext);
  v.boolean("force_cap", ps.force_cap, "limit |goal - mean|, and so the push");
  v.when(ext && ps.force_cap);
  v.num("cap_min_m", ps.cap_min_m, "m, the smallest cap", 0.0, 1e6);
  v.num("cap_max_m", ps.cap_max_m, "m, the largest cap", 0.0, 1e6);
  v.num("cap_gain", ps.cap_gain, "m of cap per m left", 0.0, 1e6);
  v.when(ext);
  v.boolean("stall_retreat", ps.stall_retreat, "back off to the regather corner when no progress is made");
  v.when(ext && ps.stall_retreat);
  v.num("stall_s", ps.stall_s, "s without progress", 0.0, 1e6);
  v.num("stall_clear_m", ps.stall_clear_m, "m, back off until the mean is this far from the object", 0.0, 1e6);
  v.when(ext);
  v.boolean("clear_corner", ps.clear_corner, "never regather in a corner the object is in");
  v.when(ext && ps.clear_corner);
  v.num("corner_clear_m", ps.corner_clear_m, "m, corners this near the object's centre are not used", 0.0, 1e6);

  auto& st = ps.steer;
  v.section("controller.pose.steer", "Alg. 2 steered by its push point (controllers/pose_steered.h)");
  v.when(alg2 && ps.variant == PoseVariant::steered);
  v.num("runup_m", st.runup_m, "m, P at least this far before the goal on the final line", 0.0, 1e6);
  v.num("switch_m", st.switch_m, "m, to the final line when d = |P - O| < switch_m", 0.0, 1e6);
  v.num("lookahead_m", st.lookahead_m, "m, pure pursuit's look-ahead", 0.01, 1e6);
  v.num("k_steer_m_per_rad", st.k_steer_m_per_rad, "m/rad, push-point offset per rad of heading error", 0.0, 1e6);
  v.num("steer_clamp_m", st.steer_clamp_m, "m, the largest push-point offset", 0.0, 1e6);
  v.num("push_cap_m", st.push_cap_m, "m, the largest |goal - mean| while pushing", 0.0, 1e6);
  v.num("slow_gain", st.slow_gain, "m of cap per m left, near the goal", 0.0, 1e6);
  v.num("slow_min_m", st.slow_min_m, "m, the smallest cap near the goal", 0.0, 1e6);
  v.num("standoff_m", st.standoff_m, "m, the staging point behind the pushed face", 0.0, 1e6);
  v.num("travel_cap_m", st.travel_cap_m, "m, the largest |goal - mean| while repositioning", 0.0, 1e6);
  v.num("clearance_m", st.clearance_m, "m, the swarm's route keeps this far from the object", 0.0, 1e6);
  v.num("wall_margin_m", st.wall_margin_m, "m, P keeps the object and the swarm behind it this far from the walls", 0.0,
        1e6);
  v.num("trim_m", st.trim_m, "m, the axis is trimmed within this of the goal along the line", 0.0, 1e6);
  v.num("trim_gain_m_per_rad", st.trim_gain_m_per_rad, "m/rad, the trim's cap per rad of axis error", 0.0, 1e6);
  v.num("stall_s", st.stall_s, "s, regather when neither swarm nor object moved for this; 0 = never", 0.0, 1e6);
  v.num("spread_along_factor", st.spread_along_factor, "regather above this x a^2/3 along the face", 0.0, 1e6);
  v.num("spread_across_factor", st.spread_across_factor, "regather above this x var_max_m2 across the face", 0.0, 1e6);
  v.num("corner_wait_s", st.corner_wait_s, "s, regathering ends this long after reaching the corner", 0.0, 1e6);
  v.num("done_m", st.done_m, "m, done within this of the goal per world axis", 0.0, 1e6);
  v.num("done_rad", st.done_rad, "rad, ... and the axis within this of the goal angle", 0.0, 3.2);
  v.num("resume_m", st.resume_m, "m, while done, pushing resumes beyond this", 0.0, 1e6);
  v.num("resume_rad", st.resume_rad, "rad, ... or beyond this axis error", 0.0, 3.2);
  v.num("hold_retreat_m", st.hold_retreat_m, "m, once done the swarm backs this far from the face", 0.0, 1e6);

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

/// Start layouts, sizes and combinations that the field ranges cannot express; throws gs::Error
/// naming the line where the input set the field (scenario_validate.cpp).
void validate(const Scenario& s, const std::string& source, const Origins& origins);

/// The warnings of one load, per input in `sources` (the file, then each --set) in that order
/// (scenario_warnings.cpp).
std::vector<ScenarioWarning> warnings_of(const Scenario& s, const Origins& origins,
                                         const std::vector<std::string>& sources);

}  // namespace gs::scenario_detail
