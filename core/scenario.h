// SPDX-License-Identifier: MIT
// gs::Scenario: the constant description of one simulation (MuJoCo's mjModel, for a swarm).
//
// A Scenario says what is simulated: the workspace, the robots and their start layout, the
// object, the physics options, the controller and its parameters, the duration, the seed and the
// noise. It never changes while a World steps. Every field has a default (the settings of the
// original simulations unless a field says otherwise) and states its unit in its name or comment.
//
// World frame (everywhere in globalswarm): x right, y up, angles counter-clockwise from +x, SI
// units. The original simulations drew in a y-down screen frame at 30 px per m; their positions
// map to ours as (x, H - y) and their angles change sign. An object's
// angle is the angle of its MAJOR axis from the world x-axis (the paper's O_theta).
//
// Scenarios are TOML files (see load_scenario_file). Built-in ones, one per task of the paper,
// are listed by builtin_scenarios().
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace gs {

struct WorkspaceDef {
  double width_m = 37.333333333333336;  ///< inner free width plus the 0.2 m wall overlap (1120 px / 30)
  double height_m = 21.0;               ///< 630 px / 30
  double wall_inset_m = 0.2;            ///< walls occupy [0, inset] at each side; free region [inset, W - inset]
  double wall_friction = 0.0;           ///< Box2D friction coefficient of the walls
  double wall_restitution = 1.0;
};

enum class Layout { grid, random };

struct RobotsDef {
  int count = 144;
  double radius_m = 0.2;
  double density_kg_m2 = 1.0;  ///< mass = density * pi r^2 = 0.1257 kg at the defaults
  double friction = 0.0;
  double restitution = 0.1;
  Layout layout = Layout::grid;
  // grid: robot i at (grid_x0_m + pitch*(i % columns), grid_y0_m + pitch*(i / columns))
  double grid_x0_m = 2.0;
  double grid_y0_m = 16.0;
  int grid_columns = 12;
  double grid_pitch_m = 0.4;
  // random: uniform, non-overlapping, in [box_x0_m, box_x1_m] x [box_y0_m, box_y1_m], from the seed
  double box_x0_m = 1.0, box_y0_m = 1.0, box_x1_m = 6.0, box_y1_m = 6.0;
};

enum class ObjectKind { none, rectangle, door };

struct ObjectDef {
  ObjectKind kind = ObjectKind::door;
  double length_m = 12.0;           ///< along the major axis (L)
  double width_m = 0.2;             ///< along the minor axis
  double x_m = 18.666666666666668;  ///< centre of mass (rectangle); ignored for the door
  double y_m = 6.2;
  double theta_rad = 1.5707963267948966;  ///< major-axis angle at start
  double density_kg_m2 = 100.0;
  double friction = 0.0;
  double restitution = 0.0;
  // door: hinged at one end to a static pivot disc; the door's centre is
  // pivot + (L/2)(cos theta, sin theta)
  double pivot_x_m = 18.666666666666668;
  double pivot_y_m = 0.2;
  double pivot_radius_m = 0.5;
};

enum class RobotDynamics { overdamped, damped };
/// How the global input reaches the robots. force: the controller's force u_N on every robot
/// (the paper's simulations). lights: the kilobot rig; u_N's direction selects lit lights and every
/// robot drives toward them (core/kilobot.h), with the [kilobot] speed and response time.
enum class RobotInput { force, lights };
enum class LightChoice { nearest, share };
enum class ObjectContact { quasistatic, damped, coulomb };
/// How overlaps are pushed apart at the end of a step (core/equalized_position_solver.h).
/// box2d: Box2D 2.4.1's own position iterations, which share a correction by inverse mass.
/// equalized: Box2dWeb 2.1a's rule, the original simulations' engine: every dynamic body counts as
/// mass 1, so a robot pressed into a heavy object moves the object as far as itself.
enum class PositionCorrection { box2d, equalized };

struct PhysicsDef {
  double dt_s = 1.0 / 60.0;
  int velocity_iterations = 10;
  int position_iterations = 10;
  /// Box2D continuous collision (time of impact) against static bodies, on in the original.
  /// Off is faster (17 % for `door`, 20x for 1,000 robots piled into a corner), but in such
  /// dense pile-ups robots can then be pushed through the walls (the run stops with an error).
  bool continuous = true;
  /// box2d or equalized (see PositionCorrection); the same position_iterations either way.
  PositionCorrection position_correction = PositionCorrection::box2d;
  /// overdamped: every robot's velocity is reset before each force (the original's semantics);
  /// damped: velocities carry over, with robot_damping_per_s as Box2D linear damping.
  RobotDynamics robot_dynamics = RobotDynamics::overdamped;
  /// Box2D 2.4 linear/angular damping of the robots, 1/s. The original's c = 1 under Box2D 2.1's
  /// formula v*(1 - h c), which the original simulations ran under, equals c' = c / (1 - h c) = 1.016949
  /// under 2.4's v/(1 + h c).
  double robot_damping_per_s = 1.0169491525423728;
  /// quasistatic: object velocity removed before each step (the original door, damping 120);
  /// damped: Box2D damping object_damping_per_s; coulomb: a friction joint to the ground.
  ObjectContact object_contact = ObjectContact::quasistatic;
  double object_damping_per_s = 9.230769230769232;  ///< the original's c = 8, converted as above
  double object_ground_friction = 0.3;              ///< Coulomb coefficient mu (coulomb mode): max force mu m g
  double gravity_mps2 = 9.81;                       ///< only for the normal force of ground friction
  RobotInput input = RobotInput::force;
};

/// The kilobot rig of the paper's §V: a table with its origin at the south-west corner (x east,
/// y north, metres; in lights mode the world frame is the table frame) and eight lights, bit 0 = N,
/// 1 = NE, 2 = E, 3 = SE, 4 = S, 5 = SW, 6 = W, 7 = NW. By default the lights stand at the vertices
/// of a light_square_m square centred on the table (edge midpoints N/E/S/W, corners for the
/// diagonals), light_height_m above it; light_x_m/light_y_m/light_z_m (8 values each) override that.
struct RigDef {
  double table_width_m = 1.5;                           ///< along x (east)
  double table_height_m = 1.2;                          ///< along y (north)
  double light_square_m = 6.0;                          ///< side of the square whose vertices hold the lights
  double light_height_m = 1.5;                          ///< above the table plane
  std::vector<double> light_x_m, light_y_m, light_z_m;  ///< explicit positions (table frame), or empty
};

/// The kilobot motion model of lights mode: phototaxis toward the lit lights at a terminal speed,
/// with a first-order response (linear damping 1/response_time_s) and heading noise.
struct KilobotDef {
  double speed_mps = 0.01;         ///< terminal speed under a steady light (mean, noise included)
  double response_time_s = 0.5;    ///< time constant of the first-order velocity response
  double heading_noise_rad = 0.0;  ///< sd of a Gaussian heading error, drawn per robot per step
  /// nearest: the light nearest u's direction; share: the two neighbouring lights in turn, each
  /// for a fraction of share_period_s proportional to u's angular closeness to it.
  LightChoice light_choice = LightChoice::nearest;
  double share_period_s = 1.0;
  /// A fixed light program that replaces the controller's choice (calibration runs): the masks
  /// (integers 0..255) are lit in turn, each for program_period_s, cycled. Empty = the controller.
  std::vector<double> program_masks;
  double program_period_s = 5.0;
};

struct NoiseDef {
  /// Brownian force per robot per step, N: uniform direction, magnitude uniform in [0, brownian_force_N].
  double brownian_force_N = 0.0;
};

struct RunDef {
  double duration_s = 20.0;
  unsigned long long seed = 1;
  int log_every = 1;      ///< trajectory.csv stride, steps
  int robots_every = 10;  ///< robots.csv stride, steps
  /// Pose controllers: stop before duration_s once the outcome is decided (core/outcome.h: the
  /// goal held for 30 s); duration_s is then the timeout.
  bool stop_when_decided = false;
};

/// The task laws. Each reads its own table, [controller.<name>] (see docs/scenarios.md).
enum class ControllerType { mean, torque, orientation, translation, line, pose_naive, pose };
/// Where variance control regathers: a fixed corner; one of two by the target angle (the
/// original pages); or `behind`, the workspace corner farthest behind the current push, so
/// that the regathered swarm meets the object from the side it must push from (Alg. 2, the only
/// task that states a push direction; the others regather at the fixed corner).
enum class CornerRule { fixed, by_target, behind };

struct HysteresisDef {
  bool enabled = true;
  double var_max_m2 = 9.0;  ///< enter regather when either variance exceeds this
  double var_min_m2 = 2.0;  ///< leave when both are below this
  /// Extra enter trigger: swarm mean within this distance (per axis) of its goal, m; 0 = off.
  /// The door task uses 0.5 m, as the original door page did: the swarm has flowed past the door.
  double reach_trigger_m = 0.5;
  CornerRule corner_rule = CornerRule::fixed;
  double corner_x_m = 0.0, corner_y_m = 21.0;         ///< fixed corner, or the one for targets below 90 deg
  double corner_alt_x_m = 0.0, corner_alt_y_m = 0.0;  ///< by_target: corner for targets at or above 90 deg
};

/// [controller.mean]: steer the swarm mean to a fixed goal.
struct MeanDef {
  double goal_x_m = 0.0, goal_y_m = 0.0;
};

/// Eq. (5) as printed, measured from the pivot, or the original simulation's variant.
enum class TorqueLaw { paper, original };
/// [controller.torque]: pure torque on a hinged door, eq. (5) (controllers/torque.h).
struct TorqueDef {
  double C = 0.625;  ///< push point as a fraction of the door length L, measured from the pivot
  /// paper: g = pivot + C L (cos O_theta, sin O_theta) (eq. 5, measured from the pivot);
  /// original: g = COM + (C L - L/2) (cos(O_theta - a), sin(O_theta - a)), a = atan2(0.5, L/2)
  TorqueLaw law = TorqueLaw::paper;
};

/// Eq. (6), or the bang-bang law that produced the data of Fig. 3 (controllers/orientation.h).
enum class OrientationLaw { eq6, fixed_point };
/// [controller.orientation]: orientation control of a free object to a schedule of targets.
struct OrientationDef {
  OrientationLaw law = OrientationLaw::eq6;
  double k_orient_m_per_rad = 10.0;  ///< K_orient of eq. (6)
  double orient_clamp_m = 4.0;       ///< |offset| clamp of eq. (6), m; 0 = none
  /// fixed_point law: the goal's offsets along and across the axis (6 m and 4 m in the original
  /// Fig. 3 page: the half-length of the 12 m object and two thirds of it)
  double fixed_point_along_m = 6.0;
  double fixed_point_across_m = 4.0;
  std::vector<double> targets_rad = {1.0471975511965976};  ///< major-axis targets, cycled
  int target_every_steps = 0;                     ///< switch to the next target every N steps; 0 = keep the first
  bool park_when_reached = false;                 ///< latch "reached" and park the swarm until the next target
  double reached_tol_rad = 0.008726646259971648;  ///< 0.5 deg; read only with park_when_reached
  double park_x_m = 2.0, park_y_m = 19.0;
  double park_alt_x_m = 2.0, park_alt_y_m = 2.0;  ///< park point for targets at or above 90 deg
};

/// [controller.translation]: straight translation while regulating the orientation, eq. (7).
struct TranslationDef {
  double k_tau_m_per_rad = 7.0;  ///< K_tau of eq. (7)
  double k_tau_clamp_m = 0.0;    ///< |offset| clamp of eq. (7), m; 0 = none
  double goal_theta_rad = 1.5707963267948966;
  double push_dir_rad = 0.0;  ///< direction the object is pushed, from +x
};

/// Eq. (9) as printed, or the law the original simulation used for Fig. 5 (controllers/line.h).
enum class LineLaw { paper, original };
/// [controller.line]: line following with perpendicular orientation, eqs. (8)-(9).
struct LineDef {
  double a = 0.5, b = 0.8660254037844386, c = -39.55255888325765;  ///< the line a x + b y + c = 0 (c in m)
  LineLaw law = LineLaw::paper;
  double k_line = 0.3;            ///< K_p of eq. (9), m per m
  double k_tau_m_per_rad = 10.0;  ///< K_tau of eq. (9)
  /// original law only: its clamp (2/3 of the half-length of the 20 m object), the target angle
  /// of its first phase (120 deg) and the distance (infinity norm) at which it switches to the line.
  double clamp_m = 6.666666666666667;
  double approach_theta_rad = 2.0943951023931957;
  double approach_tol_m = 2.5;
};

/// Alg. 2 as the paper prints it, with the named additions of PoseDef (controllers/pose.h), or
/// steered by its push point (controllers/pose_steered.h, the default).
enum class PoseVariant { printed, extended, steered };

/// [controller.pose.steer]: Alg. 2 steered by its push point (controllers/pose_steered.h). The
/// object, pushed on a broad face by a swarm whose contact is frictionless, moves along that
/// face's normal and turns with the push point's offset along it: it is steered like a car.
struct SteerDef {
  double runup_m = 10.0;           ///< P at least this far before G along the final line
  double switch_m = 3.0;           ///< the phase switch of lines 12-13: d = |P - O| < switch_m
  double lookahead_m = 5.0;        ///< pure pursuit: the point followed is this far ahead on the line
  double k_steer_m_per_rad = 8.0;  ///< push-point offset along the face per rad of heading error
  double steer_clamp_m = 4.0;      ///< the largest offset (the face's half-length is 6 m)
  double push_cap_m = 1.5;         ///< the largest |goal - mean| while pushing: K_p * this per robot
  double slow_gain = 0.3;          ///< near G the cap is slow_gain * (distance left), at least slow_min_m
  double slow_min_m = 0.3;
  double standoff_m = 2.0;           ///< the staging point: this far behind the pushed face
  double travel_cap_m = 3.0;         ///< the largest |goal - mean| while repositioning
  double clearance_m = 1.5;          ///< the swarm's route keeps this far from the object
  double wall_margin_m = 1.0;        ///< P keeps the object, and the swarm behind it, this far from every wall
  double trim_m = 0.5;               ///< within this of G along the line, the axis is trimmed (mode orient)
  double trim_gain_m_per_rad = 3.0;  ///< the trim's cap per rad of axis error (at most slow_min_m)
  double stall_s = 10.0;             ///< neither swarm (1 m) nor object (0.3 m, 3 deg) moved for this: regather
  /// At the face, the swarm regathers when its variance along the face exceeds spread_along_factor
  /// times a^2 / 3 (a uniform spread over the whole face of half-length a), or across it exceeds
  /// spread_across_factor times the hysteresis' var_max_m2; elsewhere by var_max_m2 as the paper.
  double spread_along_factor = 1.6;
  double spread_across_factor = 2.0;
  double corner_wait_s = 6.0;               ///< regathering ends this long after the corner is reached, compact or not
  double done_m = 0.7;                      ///< done: the centre this near G per world axis ...
  double done_rad = 0.05235987755982988;    ///< ... and the axis this near goal_theta (3 deg)
  double resume_m = 0.9;                    ///< while done, pushing resumes beyond this ...
  double resume_rad = 0.07853981633974483;  ///< ... or this (4.5 deg)
  double hold_retreat_m = 4.0;              ///< once done, the swarm backs away from the face this far
};
/// [controller.pose]: Alg. 2, pose control by line following (controllers/pose.h).
struct PoseDef {
  double x_m = 40.0, y_m = 22.0, theta_rad = 1.0471975511965976;  ///< the goal pose (major-axis angle)
  double C_m = 0.9;  ///< switch from the auxiliary line to the final line when d = |P - O| < C (C < 1)
  /// steered (the default): steered by its push point, with the settings of `steer`
  /// (controllers/pose_steered.h); printed: Alg. 2's phases, lines and switch only (no turn in
  /// place, no push direction for the regather corner, none of the switches below); extended: the
  /// earlier default, with the quarter turn and each addition below that is on (off by default).
  PoseVariant variant = PoseVariant::steered;
  /// quarter turn: turn the object in place (eq. 6) while its axis error exceeds enter, until below exit.
  bool quarter_turn = true;
  double orient_enter_rad = 0.2617993877991494;  ///< 15 deg
  double orient_exit_rad = 0.08726646259971647;  ///< 5 deg
  double k_orient_m_per_rad = 10.0;              ///< eq. (6), turning in place
  double orient_clamp_m = 4.0;                   ///< m; 0 = none
  double k_tau_m_per_rad = 7.0;                  ///< eq. (7), the pushes
  double k_tau_clamp_m = 0.0;                    ///< m; 0 = none
  /// Done (force off) with the COM within stop_radius_m (per axis) of the goal and the axis
  /// within T_theta_rad of the goal angle; 0 = never.
  double stop_radius_m = 0.0;
  double T_theta_rad = 0.08726646259971647;  ///< 5 deg
  /// hold: once done, the swarm backs away from the object to a point hold_retreat_m beyond its
  /// mean (away from the object's centre) and gathers there, instead of resting against it.
  bool hold = false;
  double hold_retreat_m = 8.0;
  /// safe line: P (lines 5-6) is kept on the part of the final line whose points are at least
  /// wall_margin_m from every wall, so that phase 1 does not push the object into a wall.
  bool safe_line = false;
  double wall_margin_m = 8.0;
  /// force cap: the swarm's goal is moved toward its mean so that |goal - mean| <= r, with
  /// r = clamp(cap_gain * distance left, cap_min_m, cap_max_m): eq. (4) then pushes with at most
  /// K_p r per robot, against overshoot and runs across the workspace.
  bool force_cap = false;
  double cap_min_m = 1.0, cap_max_m = 3.0, cap_gain = 0.25;
  /// stall retreat: when the distance left and the axis error have not improved for stall_s, the
  /// swarm backs off to the regather corner until its mean is stall_clear_m from the object's
  /// centre (a swarm wrapped around the object's end can hold its mean on its goal, u = 0).
  bool stall_retreat = false;
  double stall_s = 20.0;
  double stall_clear_m = 14.0;
  /// clear corner: the regather corner is never one within corner_clear_m of the object's centre
  /// (the swarm would be trapped between the object and the walls there).
  bool clear_corner = false;
  double corner_clear_m = 14.0;
  SteerDef steer;  ///< variant "steered"
};

/// [controller.pose-naive]: Alg. 1, naive pose control by pushes along the goal's axes.
struct PoseNaiveDef {
  double x_m = 40.0, y_m = 22.0, theta_rad = 1.0471975511965976;       ///< the goal pose (major-axis angle)
  double T_x_m = 1.0, T_y_m = 1.0, T_theta_rad = 0.08726646259971647;  ///< Alg. 1's thresholds (5 deg)
  double k_orient_m_per_rad = 10.0;                                    ///< eq. (6), the orient stage
  double orient_clamp_m = 4.0;                                         ///< m; 0 = none
  double k_tau_m_per_rad = 7.0;                                        ///< eq. (7), the translate stages
  double k_tau_clamp_m = 0.0;                                          ///< m; 0 = none
  double stop_radius_m = 0.0;  ///< force off with the COM within this (per axis) of the goal; 0 = never
};

/// The controller: the task law of `type`, which reads only its own settings, then PD control of
/// the swarm mean (eq. 4) and variance control, which every task shares. Every task's settings
/// are present (and checked) whatever the type, so that the type can change on the command line;
/// to_toml writes only the active one (docs/scenarios.md).
struct ControllerDef {
  ControllerType type = ControllerType::torque;
  double kp_N_per_m = 12.0;   ///< PD proportional gain, eq. (4)
  double kd_N_s_per_m = 0.5;  ///< PD derivative gain, eq. (4)
  HysteresisDef hysteresis;
  MeanDef mean;
  TorqueDef torque;
  OrientationDef orientation;
  TranslationDef translation;
  LineDef line;
  PoseDef pose;             ///< Alg. 2
  PoseNaiveDef pose_naive;  ///< Alg. 1
};

/// The goal pose of a pose controller (Alg. 1 or Alg. 2); nullopt for every other type.
std::optional<Pose> goal_pose(const ControllerDef& c);

struct Scenario {
  std::string name = "custom";
  std::string description;
  WorkspaceDef workspace;
  RobotsDef robots;
  ObjectDef object;
  PhysicsDef physics;
  NoiseDef noise;
  RunDef run;
  ControllerDef controller;
  RigDef rig;
  KilobotDef kilobot;
  std::string calibration_file;  ///< set by --calibration; recorded for provenance
};

/// A setting that was read but is written in an older form, or that this scenario does not read
/// (docs/scenarios.md, "What a scenario reads, and the warnings"). Loading goes on; the CLI
/// prints each one as a line "globalswarm: warning: FILE:LINE: field 'KEY': MESSAGE" on stderr.
///
/// Why it exists: files written before the controller settings had a table per type (every run
/// folder's scenario.toml, old figure overrides and sweep files) must keep loading, with a word on
/// the new names; and a setting that has no effect (a [controller.line] table in a torque
/// scenario, noise.brownian_force_N in lights mode) must not be dropped in silence. A library
/// caller (a Python binding, a GUI) gets them as values rather than as text on stderr.
struct ScenarioWarning {
  std::string source;   ///< the file, "builtin:NAME" or "--set KEY=VALUE"
  long line = 0;        ///< 1-based line in source; 0 for a remark on the whole source
  std::string field;    ///< the key as written, e.g. "controller.C"; empty for a summary
  std::string message;  ///< e.g. "an old key: now controller.torque.C"
  /// "SOURCE:LINE: field 'FIELD': MESSAGE", as gs::input_error formats errors.
  std::string text() const;
};
/// Where warnings go: appended to `*warnings` when it is given; else each is printed to stderr
/// as "globalswarm: warning: <text>" (so that no caller drops them by omission).
using ScenarioWarnings = std::vector<ScenarioWarning>;

/// Loads a scenario from a TOML file. Unknown keys, wrong types and out-of-range values throw
/// gs::Error naming the file, line and key. `overrides` are "key=value" strings (for example
/// "controller.torque.C=1.0", "robots.count=400"), applied on top of the file with the same
/// checks. Old flat [controller] keys (docs/scenarios.md has the table) are still read, into every
/// controller table that has the setting, with a warning naming the new key.
Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides = {},
                            ScenarioWarnings* warnings = nullptr);
/// Same, from TOML text; `source_name` is used in messages.
Scenario load_scenario_text(const std::string& toml_text, const std::string& source_name,
                            const std::vector<std::string>& overrides = {}, ScenarioWarnings* warnings = nullptr);
/// Resolves SCENARIO: a built-in name or a TOML path.
Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides = {},
                       ScenarioWarnings* warnings = nullptr);

/// What to_toml writes.
enum class TomlKeys {
  read,  ///< only what this scenario reads: the active controller's table, no settings its mode ignores
  all,   ///< every key of every table (a base for overrides that may change the type or the mode)
};
/// The fully resolved scenario as TOML, in the current key names. With TomlKeys::read (run
/// folders, `scenarios --show`), load_scenario_text(to_toml(s)) gives back, bit for bit, every
/// value the run reads (the others take their defaults) and no warning; with TomlKeys::all,
/// every value.
std::string to_toml(const Scenario& s, TomlKeys keys = TomlKeys::read);

struct BuiltinScenario {
  const char* name;
  const char* summary;
  const char* toml;
};
/// The built-in scenarios, one per task of the paper.
const std::vector<BuiltinScenario>& builtin_scenarios();

const char* to_string(ControllerType t);

}  // namespace gs
