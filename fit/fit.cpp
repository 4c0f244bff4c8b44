// SPDX-License-Identifier: MIT
#include "fit/fit.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/kilobot.h"
#include "core/world.h"
#include "fit/friction_bracket.h"
#include "fit/parallel_for.h"

namespace gs::fit {
namespace {

// The simulator set up as the recording's rig: its table as the workspace (no inset), its lights,
// robot radius and object size, kilobots driven by the lights with damped dynamics.
void use_recorded_rig(const Recording& rec, Scenario& s) {
  s.workspace.width_m = rec.rig.rig.table_width_m;
  s.workspace.height_m = rec.rig.rig.table_height_m;
  s.workspace.wall_inset_m = 0;
  s.rig = rec.rig.rig;
  s.robots.radius_m = rec.rig.robot_radius_m;
  if (rec.rig.object_length_m > 0) {
    s.object.length_m = rec.rig.object_length_m;
    s.object.width_m = rec.rig.object_width_m;
  }
  s.physics.input = RobotInput::lights;
  s.physics.robot_dynamics = RobotDynamics::damped;
}


struct Track {
  std::vector<double> t, x, y;
};

// The cleaned tracks: detections per id in time order, gross outliers dropped (a detection far
// from the median of its +-5 neighbours).
std::map<int, Track> clean_tracks(const Recording& rec, double outlier_m, long& dropped) {
  std::map<int, Track> raw;
  for (const auto& d : rec.robots) {
    auto& tr = raw[d.id];
    tr.t.push_back(d.t_s);
    tr.x.push_back(d.x_m);
    tr.y.push_back(d.y_m);
  }
  std::map<int, Track> out;
  std::vector<double> bx, by;
  for (auto& [id, tr] : raw) {
    const long n = long(tr.t.size());
    Track& c = out[id];
    for (long k = 0; k < n; ++k) {
      bx.clear();
      by.clear();
      for (long j = std::max(0L, k - 5); j <= std::min(n - 1, k + 5); ++j)
        if (j != k) {
          bx.push_back(tr.x[std::size_t(j)]);
          by.push_back(tr.y[std::size_t(j)]);
        }
      bool keep = true;
      if (bx.size() >= 4) {
        auto med = [](std::vector<double>& v) {
          std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
          return v[v.size() / 2];
        };
        const double mx = med(bx), my = med(by);
        keep = std::hypot(tr.x[std::size_t(k)] - mx, tr.y[std::size_t(k)] - my) <= outlier_m;
      }
      if (!keep) {
        ++dropped;
        continue;
      }
      c.t.push_back(tr.t[std::size_t(k)]);
      c.x.push_back(tr.x[std::size_t(k)]);
      c.y.push_back(tr.y[std::size_t(k)]);
    }
  }
  return out;
}

// Position of a track at time t by linear interpolation, if a sample lies within max_gap_s.
bool track_at(const Track& tr, double t, double max_gap_s, Vec2& p) {
  if (tr.t.empty()) return false;
  auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t);
  const std::size_t k = std::size_t(it - tr.t.begin());
  if (k == tr.t.size()) {
    if (t - tr.t.back() > max_gap_s) return false;
    p = {tr.x.back(), tr.y.back()};
    return true;
  }
  if (k == 0 || tr.t[k] == t) {
    if (tr.t[k] - t > max_gap_s) return false;
    p = {tr.x[k], tr.y[k]};
    return true;
  }
  const double t0 = tr.t[k - 1], t1 = tr.t[k];
  if (std::min(t - t0, t1 - t) > max_gap_s) return false;
  const double f = (t - t0) / (t1 - t0);
  p = {tr.x[k - 1] + f * (tr.x[k] - tr.x[k - 1]), tr.y[k - 1] + f * (tr.y[k] - tr.y[k - 1])};
  return true;
}

bool object_at(const std::vector<ObjectSample>& ob, double t, Pose& p) {
  if (ob.empty()) return false;
  auto it = std::lower_bound(ob.begin(), ob.end(), t, [](const ObjectSample& o, double v) { return o.t_s < v; });
  std::size_t k = std::size_t(it - ob.begin());
  if (k == ob.size()) k = ob.size() - 1;
  if (k > 0 && it != ob.end() && it->t_s != t) {
    const auto &a = ob[k - 1], &b = ob[k];
    const double f = (t - a.t_s) / (b.t_s - a.t_s);
    p = {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), a.theta_rad + f * (b.theta_rad - a.theta_rad)};
    return true;
  }
  p = {ob[k].x_m, ob[k].y_m, ob[k].theta_rad};
  return true;
}

double rect_distance(Pose o, double half_l, double half_w, Vec2 p) {
  const Vec2 d = p - o.position();
  const double c = std::cos(o.theta_rad), s = std::sin(o.theta_rad);
  const double u = std::abs(c * d.x + s * d.y) - half_l, v = std::abs(-s * d.x + c * d.y) - half_w;
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0)) + std::min(std::max(u, v), 0.0);
}

unsigned mask_at(const std::vector<LightChange>& l, double t) {
  unsigned m = 0;
  for (const auto& c : l) {
    if (c.t_s > t) break;
    m = c.mask;
  }
  return m;
}

// ---- stage 1 ----

// One segment's centred residuals (the start offset projected out), templated for autodiff.
//
// The model is the simulator's own discrete dynamics (core/kilobot.h, Box2D's semi-implicit Euler
// with the kilobot damping): per step of dt, v_{k+1} = a v_k + (1 - a) s h_k with a = exp(-dt/tau)
// and x_{k+1} = x_k + dt v_{k+1}, h_k the heading toward the lit lights from the robot's position.
// Over m steps with a constant heading h, v / s goes from u to h + (u - h) a^m and the position
// moves s [h m dt + (u - h) c (1 - a^m)], c = dt a / (1 - a) = dt / (exp(dt / tau) - 1): that is
// tau - dt / 2 + O(dt^2 / tau), so the continuous first-order response (c = tau) reads tau about
// half a step short. The segment is integrated over its knots (the recorded times and the light
// change), a^m = exp(-L / tau) for an interval of length L, with the heading of each interval
// taken at the recorded position at its start: a robot's heading turns as it moves (the lights
// are a few metres away), which a single heading per phase would leave as a bias of ~0.8 % in tau.
struct SegmentCost {
  std::vector<double> t, ox, oy;  // t from the change; observations centred on their mean
  Vec2 dpp, d0;                   // headings of the phase before the previous one and the previous one
  double T0 = 0;                  // duration of the previous phase, s
  double dt = 0;                  // simulator step, s (0: the continuous first-order response)
  // knots after the first sample: interval length, its heading, the sample ending it (-1: the change)
  std::vector<double> L;
  std::vector<Vec2> h;
  std::vector<int> sample;

  template <class T>
  T amplitude(const T& tau) const {
    using std::expm1;
    if (dt <= 0) return tau;
    return dt / expm1(dt / tau);
  }

  template <class T>
  bool operator()(const T* s, const T* tau, T* r) const {
    using std::exp;
    const std::size_t n = t.size();
    const T c = amplitude(tau[0]);
    // Velocity / s at the first sample: the previous phase started from steady motion along dpp
    // (its own transient is modelled, so the steady-state assumption is pushed back one phase).
    const T e0 = exp(-(t[0] + T0) / tau[0]);
    T ux = d0.x + (dpp.x - d0.x) * e0, uy = d0.y + (dpp.y - d0.y) * e0;
    T gx(0.0), gy(0.0);
    r[0] = gx;
    r[1] = gy;
    for (std::size_t j = 0; j < L.size(); ++j) {
      const T A = exp(-L[j] / tau[0]);
      const T f = c * (1.0 - A);
      gx += s[0] * (h[j].x * L[j] + (ux - h[j].x) * f);
      gy += s[0] * (h[j].y * L[j] + (uy - h[j].y) * f);
      ux = h[j].x + (ux - h[j].x) * A;
      uy = h[j].y + (uy - h[j].y) * A;
      if (sample[j] >= 0) {
        r[2 * sample[j]] = gx;
        r[2 * sample[j] + 1] = gy;
      }
    }
    T mx(0.0), my(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      mx += r[2 * k];
      my += r[2 * k + 1];
    }
    mx /= double(n);
    my /= double(n);
    for (std::size_t k = 0; k < n; ++k) {
      r[2 * k] = ox[k] - (r[2 * k] - mx);
      r[2 * k + 1] = oy[k] - (r[2 * k + 1] - my);
    }
    return true;
  }
};

struct Stage1Data {
  std::vector<SegmentCost> costs;
  std::vector<Segment> segs;
  std::vector<double> mean_x, mean_y;
  long samples = 0;
};

Stage1Data select_segments(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks,
                           const FitOptions& opt) {
  Stage1Data d;
  const auto& rig = rec.rig;
  const auto lights = kilobot::light_positions(rig.rig);
  const double r = rig.robot_radius_m, W = rig.rig.table_width_m, H = rig.rig.table_height_m;
  const double hz = rig.camera_hz;
  const bool has_obj = !rec.object.empty();
  const double half_l = (rig.object_length_m > 0 ? rig.object_length_m : base.object.length_m) / 2;
  const double half_w = (rig.object_width_m > 0 ? rig.object_width_m : base.object.width_m) / 2;
  const double t_last = rec.robots.empty() ? 0 : rec.robots.back().t_s;

  // Spatial check of one sample: walls, other robots (interpolated), object.
  auto is_free = [&](int id, double t, Vec2 p) {
    const double wc = r + opt.wall_clearance_m;
    if (p.x < wc || p.y < wc || p.x > W - wc || p.y > H - wc) return false;
    const double rc = 2 * r + opt.robot_clearance_m;
    for (const auto& [j, tj] : tracks) {
      if (j == id) continue;
      Vec2 q;
      if (track_at(tj, t, 1.0, q) && std::hypot(q.x - p.x, q.y - p.y) < rc) return false;
    }
    if (has_obj) {
      Pose o;
      if (object_at(rec.object, t, o) && rect_distance(o, half_l, half_w, p) < r + opt.object_clearance_m) return false;
    }
    return true;
  };

  // The light changes are independent: selected on `jobs` threads, each into its own part, the
  // parts joined in change order (the same segments in the same order for any thread count).
  std::vector<Stage1Data> parts(rec.lights.size());
  const std::size_t changes = rec.lights.empty() ? 0 : rec.lights.size() - 1;
  parallel_for(changes, opt.jobs > 0 ? opt.jobs : default_jobs(), [&](std::size_t ci) {
    const std::size_t c = ci + 1;
    Stage1Data& d = parts[c];
    const auto& ch = rec.lights[c];
    const unsigned m0 = rec.lights[c - 1].mask, m1 = ch.mask;
    if (m0 == m1) return;
    if (ch.t_s - rec.lights[c - 1].t_s < opt.min_prev_phase_s) return;
    double t_end = ch.t_s + opt.window_s;
    if (c + 1 < rec.lights.size()) t_end = std::min(t_end, rec.lights[c + 1].t_s);
    t_end = std::min(t_end, t_last);
    const double t_begin = ch.t_s - opt.pre_s;
    if (t_end - ch.t_s < 1.0) return;
    const double expected = (t_end - t_begin) * hz;
    for (const auto& [id, tr] : tracks) {
      auto lo = std::lower_bound(tr.t.begin(), tr.t.end(), t_begin);
      auto hi = std::upper_bound(tr.t.begin(), tr.t.end(), t_end);
      const std::size_t a = std::size_t(lo - tr.t.begin()), b = std::size_t(hi - tr.t.begin());
      if (double(b - a) < opt.min_coverage * expected || b - a < 5) continue;
      bool free = true;
      for (std::size_t k = a; k < b && free; ++k) free = is_free(id, tr.t[k], {tr.x[k], tr.y[k]});
      if (!free) continue;
      const Vec2 pref{tr.x[a], tr.y[a]};
      SegmentCost sc;
      sc.dt = opt.sim_dt_s > 0 ? opt.sim_dt_s : base.physics.dt_s;
      sc.dpp = c >= 2 ? kilobot::light_direction(lights, pref, rec.lights[c - 2].mask) : Vec2{};
      sc.T0 = ch.t_s - rec.lights[c - 1].t_s;
      sc.d0 = kilobot::light_direction(lights, pref, m0);
      if (norm(sc.d0 - kilobot::light_direction(lights, pref, m1)) < 1e-6) continue;
      // Knots: the recorded times and the change; each interval's heading from its start.
      {
        double tp = tr.t[a] - ch.t_s;
        Vec2 pp = pref;
        auto knot = [&](double tk, Vec2 pk, int sample) {
          sc.L.push_back(tk - tp);
          sc.h.push_back(kilobot::light_direction(lights, pp, tk <= 1e-9 ? m0 : m1));
          sc.sample.push_back(sample);
          tp = tk;
          pp = pk;
        };
        for (std::size_t k = a + 1; k < b; ++k) {
          const double tk = tr.t[k] - ch.t_s;
          if (tp < -1e-9 && tk > 1e-9) {  // the change falls inside this interval
            const double f = -tp / (tk - tp);
            knot(0.0, pp + f * (Vec2{tr.x[k], tr.y[k]} - pp), -1);
          }
          knot(tk, {tr.x[k], tr.y[k]}, int(k - a));
        }
      }
      double mx = 0, my = 0;
      for (std::size_t k = a; k < b; ++k) {
        mx += tr.x[k];
        my += tr.y[k];
      }
      mx /= double(b - a);
      my /= double(b - a);
      Segment sg;
      sg.id = id;
      sg.t_change_s = ch.t_s;
      sg.mask_before = m0;
      sg.mask_after = m1;
      for (std::size_t k = a; k < b; ++k) {
        sc.t.push_back(tr.t[k] - ch.t_s);
        sc.ox.push_back(tr.x[k] - mx);
        sc.oy.push_back(tr.y[k] - my);
        sg.t_s.push_back(tr.t[k]);
        sg.x_m.push_back(tr.x[k]);
        sg.y_m.push_back(tr.y[k]);
      }
      d.samples += long(b - a);
      d.costs.push_back(std::move(sc));
      d.segs.push_back(std::move(sg));
      d.mean_x.push_back(mx);
      d.mean_y.push_back(my);
    }
  });
  for (auto& q : parts) {
    d.samples += q.samples;
    for (auto& x : q.costs) d.costs.push_back(std::move(x));
    for (auto& x : q.segs) d.segs.push_back(std::move(x));
    d.mean_x.insert(d.mean_x.end(), q.mean_x.begin(), q.mean_x.end());
    d.mean_y.insert(d.mean_y.end(), q.mean_y.begin(), q.mean_y.end());
  }
  return d;
}

struct Stage1Fit {
  double s = 0.01, tau = 0.5, cost = 0;
  bool cov_ok = false;
  double sd_s = NAN, sd_tau = NAN;
  double jtj_s = 0, jtj_tau = 0;
};

Stage1Fit solve_stage1(const Stage1Data& d, double s0, double tau0, double huber_a_per_res,
                       bool covariance) {
  Stage1Fit f;
  f.s = s0;
  f.tau = tau0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (const auto& c : d.costs) {
    const int nres = int(2 * c.t.size());
    auto* cf = new ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, 1, 1>(
        new SegmentCost(c), nres);
    ceres::LossFunction* loss =
        huber_a_per_res > 0 ? new ceres::HuberLoss(huber_a_per_res * std::sqrt(double(nres))) : nullptr;
    problem.AddResidualBlock(cf, loss, &f.s, &f.tau);
  }
  problem.SetParameterLowerBound(&f.s, 0, 1e-5);
  problem.SetParameterUpperBound(&f.s, 0, 1.0);
  problem.SetParameterLowerBound(&f.tau, 0, 0.01);
  problem.SetParameterUpperBound(&f.tau, 0, 30.0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.num_threads = 1;  // bit-identical results: Ceres sums the blocks in order
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  f.cost = sum.final_cost;
  if (!covariance) return f;
  // Diagonal of J^T J: a zero column means that parameter has no effect on the residuals.
  ceres::CRSMatrix J;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &J);
  for (int i = 0; i < J.num_rows; ++i)
    for (int k = J.rows[i]; k < J.rows[i + 1]; ++k)
      (J.cols[k] == 0 ? f.jtj_s : f.jtj_tau) += J.values[k] * J.values[k];
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{&f.s, &f.s}, {&f.tau, &f.tau}};
  if (cov.Compute(blocks, &problem)) {
    double vs, vt;
    cov.GetCovarianceBlock(&f.s, &f.s, &vs);
    cov.GetCovarianceBlock(&f.tau, &f.tau, &vt);
    const double N = double(sum.num_residuals), P = 2.0 + 2.0 * double(d.costs.size());
    const double scale = N > P ? 2.0 * sum.final_cost / (N - P) : NAN;
    f.sd_s = std::sqrt(vs * scale);
    f.sd_tau = std::sqrt(vt * scale);
    f.cov_ok = std::isfinite(f.sd_s) && std::isfinite(f.sd_tau);
  }
  return f;
}

void set_status(CalibratedValue& v, double value, double sd, bool cov_ok, double jtj, double jtj_max, double lo,
                double hi, double max_rel_sd, const char* name, std::vector<std::string>& msgs) {
  std::string why;
  if (jtj <= 1e-12 * jtj_max || jtj == 0) why = "the residuals do not depend on it (rank-deficient covariance)";
  else if (!cov_ok) why = "rank-deficient covariance";
  else if (value <= lo * 1.0001 || value >= hi * 0.9999) why = fmt::format("the fit ran to its bound ({})", value);
  else if (sd > max_rel_sd * value) why = fmt::format("sd {:.3g} is more than {:.0f} % of the value {:.3g}", sd, 100 * max_rel_sd, value);
  if (why.empty()) {
    v.value = value;
    v.sd = sd;
    v.status = "fitted";
  } else {
    v.value.reset();
    v.sd.reset();
    v.status = "not identifiable: " + why;
    msgs.push_back(fmt::format("{} not identifiable: {}", name, why));
  }
}

// ---- stage 2 ----

struct PushWindow {
  double t0, t1;
  std::vector<Vec2> starts, vels;
  Pose obj0;
  std::vector<double> t_rec;   // recorded object sample times after settle
  std::vector<Pose> rec;       // recorded object poses at t_rec
  Pose rec_settle;             // recorded pose at t0 + settle
  std::vector<std::pair<double, unsigned>> lights;  // (t, mask) changes inside, first at t0
};

struct WindowReplay {
  Scenario sc;
  double half_l = 1;
  double settle_s = 1;
  // Simulates one window with friction mu; writes 3 residuals per recorded sample.
  bool run(const PushWindow& w, double mu, double* r, std::vector<Pose>* sim = nullptr) const {
    Scenario s = sc;
    s.physics.object_ground_friction = mu;
    s.object.x_m = w.obj0.x_m;
    s.object.y_m = w.obj0.y_m;
    s.object.theta_rad = w.obj0.theta_rad;
    // The lights at t0 from the first control step on (a one-mask program), later changes by
    // override, set before the step whose control applies them (as in the recorded run).
    s.kilobot.program_masks = {double(w.lights.front().second)};
    s.kilobot.program_period_s = 1e6;
    World world(s, w.starts, w.vels);
    const double dt = s.physics.dt_s;
    std::size_t li = 1, k = 0;
    auto apply = [&] {
      while (li < w.lights.size() && w.lights[li].first <= w.t0 + world.time_s() + dt + 1e-9) {
        world.set_light_override(int(w.lights[li].second));
        ++li;
      }
    };
    Pose settle{};
    bool have_settle = false;
    const long steps = std::lround((w.t1 - w.t0) / dt);
    for (long st = 0; st <= steps; ++st) {
      const double t = w.t0 + world.time_s();
      if (!have_settle && t >= w.t0 + settle_s - 0.5 * dt) {
        settle = world.measurement().object;
        have_settle = true;
      }
      while (k < w.t_rec.size() && w.t_rec[k] <= t + 0.5 * dt) {
        const Pose p = world.measurement().object;
        r[3 * k] = (p.x_m - settle.x_m) - (w.rec[k].x_m - w.rec_settle.x_m);
        r[3 * k + 1] = (p.y_m - settle.y_m) - (w.rec[k].y_m - w.rec_settle.y_m);
        r[3 * k + 2] = half_l * ((p.theta_rad - settle.theta_rad) - (w.rec[k].theta_rad - w.rec_settle.theta_rad));
        if (sim) sim->push_back(p);
        ++k;
      }
      if (st == steps) break;
      apply();
      world.step();
    }
    for (; k < w.t_rec.size(); ++k) r[3 * k] = r[3 * k + 1] = r[3 * k + 2] = 0;
    // Project out each component's offset: the recorded reference pose is one noisy sample.
    const std::size_t n = w.t_rec.size();
    for (int c = 0; c < 3; ++c) {
      double m = 0;
      for (std::size_t j = 0; j < n; ++j) m += r[3 * j + c];
      m /= double(n);
      for (std::size_t j = 0; j < n; ++j) r[3 * j + c] -= m;
    }
    return true;
  }
};

// One window's replay at one friction: its residuals and the simulated object poses.
struct ReplayResult {
  std::vector<double> r;
  std::vector<Pose> sim;
};

// The replays of all pushing windows, memoized by the exact friction value. The bracket search, Ceres
// (value and central differences), the covariance, the sandwich sd and the report all ask for
// replays at the same few frictions: each (window, mu) is simulated once. A request for frictions
// not yet seen replays every window at each of them on `jobs` threads; the results are stored per
// (mu, window) and summed in window order, so nothing depends on the thread count.
class ReplayCache {
 public:
  ReplayCache(const WindowReplay& rp, const std::vector<PushWindow>& wins, int jobs, double step_rel)
      : rp_(rp), wins_(wins), jobs_(jobs), step_rel_(step_rel) {}

  void prepare(const std::vector<double>& mus) {
    std::vector<double> todo;
    for (double mu : mus)
      if (!cache_.count(mu) && std::find(todo.begin(), todo.end(), mu) == todo.end()) todo.push_back(mu);
    if (todo.empty()) return;
    const std::size_t W = wins_.size();
    std::vector<std::vector<ReplayResult>> out(todo.size(), std::vector<ReplayResult>(W));
    parallel_for(todo.size() * W, jobs_, [&](std::size_t i) {
      const std::size_t m = i / W, w = i % W;
      ReplayResult& o = out[m][w];
      o.r.resize(3 * wins_[w].t_rec.size());
      rp_.run(wins_[w], todo[m], o.r.data(), &o.sim);
    });
    for (std::size_t m = 0; m < todo.size(); ++m) cache_.emplace(todo[m], std::move(out[m]));
    replays_ += long(todo.size() * W);
  }
  const ReplayResult& at(std::size_t w, double mu) {
    prepare({mu});
    return cache_.at(mu)[w];
  }
  /// Sum of squared residuals over all windows (plain, not robust), in window order.
  double cost(double mu) {
    prepare({mu});
    double c = 0;
    for (const auto& rr : cache_.at(mu))
      for (double v : rr.r) c += v * v;
    return c;
  }
  /// The central-difference step at mu (as Ceres' numeric differentiation chooses it).
  double step(double mu) const {
    return std::max(std::sqrt(std::numeric_limits<double>::epsilon()), std::abs(mu) * step_rel_);
  }
  long replays() const { return replays_; }

 private:
  const WindowReplay& rp_;
  const std::vector<PushWindow>& wins_;
  int jobs_;
  double step_rel_;
  std::map<double, std::vector<ReplayResult>> cache_;
  long replays_ = 0;
};

// One window's residuals for Ceres, with the Jacobian by central differences of the replays. A
// request with the Jacobian asks the cache for mu and mu +- h at once, so all three batches of
// replays run in parallel (Ceres itself evaluates the blocks on one thread: its sums stay in order).
class WindowCost : public ceres::CostFunction {
 public:
  WindowCost(ReplayCache* cache, std::size_t w, int n) : cache_(cache), w_(w) {
    set_num_residuals(n);
    mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const double mu = p[0][0];
    const bool jac = jacobians && jacobians[0];
    const double h = cache_->step(mu);
    if (jac) cache_->prepare({mu, mu + h, mu - h});
    const auto& r0 = cache_->at(w_, mu).r;
    std::copy(r0.begin(), r0.end(), residuals);
    if (jac) {
      const auto &rp = cache_->at(w_, mu + h).r, &rm = cache_->at(w_, mu - h).r;
      for (std::size_t k = 0; k < r0.size(); ++k) jacobians[0][k] = (rp[k] - rm[k]) / (2 * h);
    }
    return true;
  }

 private:
  ReplayCache* cache_;
  std::size_t w_;
};

// The sd of mu from the plain cost S (sum of squared residuals) at mu and mu +- d rather than from
// the Jacobian at the difference step: the curvature H = S''/2 stands for J^T J, and the sd is the
// larger of the white-noise estimate sigma^2 / H (sigma^2 = S / dof, inflated by the residuals'
// AR(1) factor) and the cluster-robust one with the windows as clusters, whose per-window
// gradients J_w^T r_w are (S_w(mu + d) - S_w(mu - d)) / 4d. Not convex (H <= 0): no sd.
struct ProfileSd {
  bool convex = false;
  double sd = NAN;
};
ProfileSd profile_sd(ReplayCache& cache, double mu, double d, std::size_t windows, double dof, double rho) {
  cache.prepare({mu - d, mu, mu + d});
  const double s0 = cache.cost(mu), sp = cache.cost(mu + d), sm = cache.cost(mu - d);
  const double H = 0.5 * (sp - 2 * s0 + sm) / (d * d);
  if (!(H > 0)) return {};
  auto window_cost = [](const ReplayResult& rr) {
    double c = 0;
    for (double v : rr.r) c += v * v;
    return c;
  };
  const double var_white = s0 / dof / H * (1 + rho) / (1 - rho);
  double gg = 0;
  for (std::size_t w = 0; w < windows; ++w) {
    const double g = (window_cost(cache.at(w, mu + d)) - window_cost(cache.at(w, mu - d))) / (4 * d);
    gg += g * g;
  }
  const double G = double(windows);
  const double var_cluster = G > 1 ? G / (G - 1) * gg / (H * H) : 0.0;
  return {true, std::sqrt(std::max(var_white, var_cluster))};
}

// Velocity by a least-squares line through the samples within +-half_s of t.
Vec2 track_velocity(const Track& tr, double t, double half_s) {
  auto lo = std::lower_bound(tr.t.begin(), tr.t.end(), t - half_s);
  auto hi = std::upper_bound(tr.t.begin(), tr.t.end(), t + half_s);
  const std::size_t a = std::size_t(lo - tr.t.begin()), b = std::size_t(hi - tr.t.begin());
  if (b < a + 3) return {};
  double mt = 0, mx = 0, my = 0;
  for (std::size_t k = a; k < b; ++k) mt += tr.t[k], mx += tr.x[k], my += tr.y[k];
  const double n = double(b - a);
  mt /= n, mx /= n, my /= n;
  double stt = 0, stx = 0, sty = 0;
  for (std::size_t k = a; k < b; ++k) {
    stt += (tr.t[k] - mt) * (tr.t[k] - mt);
    stx += (tr.t[k] - mt) * (tr.x[k] - mx);
    sty += (tr.t[k] - mt) * (tr.y[k] - my);
  }
  return stt > 0 ? Vec2{stx / stt, sty / stt} : Vec2{};
}

void stage2(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
            FitResult& res) {
  auto& cal = res.calibration;
  auto fail = [&](const std::string& why) {
    cal.ground_friction.status = "not identifiable: " + why;
    res.messages.push_back("ground_friction not identifiable: " + why);
  };
  if (!cal.speed_mps.value || !cal.response_time_s.value) return fail("the robot parameters were not identified");
  if (base.object.kind != ObjectKind::rectangle)
    return fail("stage 2 replays a free rectangle; the base scenario's object is not one (pass --scenario)");
  WindowReplay rp;
  rp.sc = base;
  auto& s = rp.sc;
  use_recorded_rig(rec, s);
  s.physics.object_contact = ObjectContact::coulomb;
  s.kilobot.speed_mps = *cal.speed_mps.value;
  s.kilobot.response_time_s = *cal.response_time_s.value;
  s.kilobot.heading_noise_rad = 0;
  s.kilobot.program_masks.clear();
  s.noise.brownian_force_N = 0;
  rp.half_l = s.object.length_m / 2;
  rp.settle_s = opt.settle_s;

  // Pushing windows: consecutive windows of push_window_s in which the object moves.
  std::vector<PushWindow> wins;
  const double t_first = rec.object.front().t_s, t_last = rec.object.back().t_s;
  for (double t0 = t_first; t0 + opt.push_window_s <= t_last + 1e-9; t0 += opt.push_window_s) {
    PushWindow w;
    w.t0 = t0;
    w.t1 = t0 + opt.push_window_s;
    Pose a;
    object_at(rec.object, w.t0, a);
    // Did the object move in the part of the window that counts (after the settling time)? From
    // the mean poses of its first and last second, not from two single samples: with tracking
    // noise, single samples let through windows in which nothing pushed (the cost is flat in mu
    // there, above the friction that holds the object).
    auto mean_pose = [&](double ta, double tb, Pose& m) {
      long n = 0;
      m = {};
      for (const auto& o : rec.object)
        if (o.t_s >= ta - 1e-9 && o.t_s <= tb + 1e-9) m.x_m += o.x_m, m.y_m += o.y_m, m.theta_rad += o.theta_rad, ++n;
      if (n == 0) return false;
      m.x_m /= double(n), m.y_m /= double(n), m.theta_rad /= double(n);
      return true;
    };
    const double t_count = w.t0 + opt.settle_s, avg_s = std::min(1.0, 0.5 * (w.t1 - t_count));
    Pose ma, mb;
    if (!mean_pose(t_count, t_count + avg_s, ma) || !mean_pose(w.t1 - avg_s, w.t1, mb)) continue;
    if (std::hypot(mb.x_m - ma.x_m, mb.y_m - ma.y_m) + rp.half_l * std::abs(mb.theta_rad - ma.theta_rad) < opt.min_push_m)
      continue;
    w.obj0 = a;
    object_at(rec.object, w.t0 + opt.settle_s, w.rec_settle);
    for (const auto& o : rec.object)
      if (o.t_s > w.t0 + opt.settle_s + 1e-9 && o.t_s <= w.t1 + 1e-9) {
        w.t_rec.push_back(o.t_s);
        w.rec.push_back({o.x_m, o.y_m, o.theta_rad});
      }
    std::vector<Vec2> starts, vels;
    for (const auto& [id, tr] : tracks) {
      Vec2 p;
      if (!track_at(tr, w.t0, 0.5, p)) continue;
      starts.push_back(p);
      vels.push_back(track_velocity(tr, w.t0, 0.5));
    }
    // Only robots that can take part in the push are replayed: those linked to the object by a
    // chain of gaps each shorter than two robots' travel in the window (twice the fitted speed
    // times its length, for margin). Box2D solves bodies out of contact with the object's island
    // separately, so the others cannot affect it; they only cost time.
    {
      const double link = 2 * 2 * s.kilobot.speed_mps * opt.push_window_s, rr = s.robots.radius_m;
      std::vector<char> in(starts.size(), 0);
      std::vector<std::size_t> queue;
      for (std::size_t i = 0; i < starts.size(); ++i)
        if (rect_distance(w.obj0, rp.half_l, s.object.width_m / 2, starts[i]) - rr < link) in[i] = 1, queue.push_back(i);
      while (!queue.empty()) {
        const std::size_t i = queue.back();
        queue.pop_back();
        for (std::size_t j = 0; j < starts.size(); ++j)
          if (!in[j] && norm(starts[j] - starts[i]) - 2 * rr < link) in[j] = 1, queue.push_back(j);
      }
      for (std::size_t i = 0; i < starts.size(); ++i)
        if (in[i]) {
          w.starts.push_back(starts[i]);
          w.vels.push_back(vels[i]);
        }
    }
    w.lights.push_back({w.t0, mask_at(rec.lights, w.t0)});
    for (const auto& l : rec.lights)
      if (l.t_s > w.t0 && l.t_s < w.t1) w.lights.push_back({l.t_s, l.mask});
    if (w.t_rec.size() < 3 || w.starts.empty()) continue;
    wins.push_back(std::move(w));
  }
  if (wins.empty()) return fail(fmt::format("the object never moved more than {} m in a {} s window (no pushing segments)",
                                            opt.min_push_m, opt.push_window_s));

  ReplayCache cache(rp, wins, opt.jobs > 0 ? opt.jobs : default_jobs(), opt.step_rel);
  // Contacts make the objective non-smooth (engineering notes §5), so Ceres starts from a bracket
  // found on a coarse lattice and refined by a parabola.
  const FrictionStart start = bracket_friction([&](const std::vector<double>& mus) {
    cache.prepare(mus);
    std::vector<double> c;
    for (double m : mus) c.push_back(cache.cost(m));
    return c;
  });
  double best_mu = start.mu, best = start.cost;
  double mu = best_mu;
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  long nres = 0;
  for (const auto& w : wins) nres += long(3 * w.t_rec.size());
  // Huber per window, as in stage 1: a window whose replay went its own way (a contact the
  // replay resolved differently) is down-weighted beyond huber_k residual sds of the bracket's best.
  const double sigma2 = std::sqrt(best / std::max(1.0, double(nres) - 1.0 - 3.0 * double(wins.size())));
  for (std::size_t i = 0; i < wins.size(); ++i) {
    const int n = int(3 * wins[i].t_rec.size());
    ceres::LossFunction* loss = sigma2 > 0 ? new ceres::HuberLoss(opt.huber_k * sigma2 * std::sqrt(double(n))) : nullptr;
    problem.AddResidualBlock(new WindowCost(&cache, i, n), loss, &mu);
  }
  problem.SetParameterLowerBound(&mu, 0, 1e-3);
  problem.SetParameterUpperBound(&mu, 0, 10.0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  // The cost is rough at the 0.1-0.3 % level between nearby frictions (contacts resolved a step
  // earlier or later), so smaller relative decreases are noise, and more than a few iterations
  // from the bracket's vertex only chase it (10 iterations moved the dense-pack bench's second
  // noise seed from 0.281 to 0.274 and cost 2.8x the replays).
  so.max_num_iterations = 5;
  so.function_tolerance = 1e-3;
  // Each evaluation with the Jacobian replays every window three times. With bounds, Ceres' trust
  // region would add a line search along the projected step whose every trial evaluates the
  // Jacobian (18 of 27 evaluations on a 4-window case); for one bounded parameter the projection
  // is a clip and needs none. Steps below 0.1 % of mu (a tenth of the difference step) are noise.
  so.max_num_line_search_step_size_iterations = 0;
  so.parameter_tolerance = 1e-3;
  so.num_threads = 1;  // the replays run in parallel in the cache; Ceres' sums stay in block order
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  if (cache.cost(mu) > best) mu = best_mu;  // never worse than the bracket (plain, not robust, cost)

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = 1;
  ceres::Covariance cov(co);
  double sd = NAN;
  bool profile_flat = false;
  std::vector<std::pair<const double*, const double*>> blocks = {{&mu, &mu}};
  bool ok = cov.Compute(blocks, &problem);
  const double cost = 0.5 * cache.cost(mu);
  if (ok) {
    double v;
    cov.GetCovarianceBlock(&mu, &mu, &v);
    // The displacement residuals of one window are correlated in time (a model error accumulates),
    // so the white-noise covariance is too optimistic: inflate it by the AR(1) factor
    // (1 + rho) / (1 - rho), rho = lag-1 autocorrelation of the residuals within windows.
    double num = 0, den = 0;
    for (std::size_t i = 0; i < wins.size(); ++i) {
      const auto& r = cache.at(i, mu).r;
      for (std::size_t k = 0; k < r.size(); ++k) {
        den += r[k] * r[k];
        if (k >= 3) num += r[k] * r[k - 3];
      }
    }
    const double rho = den > 0 ? std::clamp(num / den, 0.0, 0.98) : 0.0;
    const double dof = double(nres) - 1.0 - 3.0 * double(wins.size());  // offsets projected out
    sd = std::sqrt(v * 2 * cost / std::max(1.0, dof) * (1 + rho) / (1 - rho));
    // Cluster-robust (sandwich) variance with the windows as clusters: the residuals of one
    // window share the replay's start state, so they are not independent. The larger sd is kept.
    const double h = cache.step(mu);
    cache.prepare({mu, mu + h, mu - h});
    double jj = 0, gg = 0;
    for (std::size_t i = 0; i < wins.size(); ++i) {
      const auto &r0 = cache.at(i, mu).r, &rp1 = cache.at(i, mu + h).r, &rm1 = cache.at(i, mu - h).r;
      double g = 0;
      for (std::size_t k = 0; k < r0.size(); ++k) {
        const double j = (rp1[k] - rm1[k]) / (2 * h);
        jj += j * j;
        g += j * r0[k];
      }
      gg += g * g;
    }
    const double G = double(wins.size());
    if (jj > 0 && G > 1) sd = std::max(sd, std::sqrt(G / (G - 1) * gg) / jj);
    // The same two estimates from the cost's profile over +-10 % of mu. Contacts make single
    // residuals jump with mu, so at the difference step the Jacobian is steep and noisy while the
    // summed cost changes slowly: on the dense-pack bench J^T J was 15x the cost's half curvature
    // over +-10 %, and the local sds (about 1 %) did not cover errors of 1.4-2 % between noise seeds.
    const ProfileSd prof = profile_sd(cache, mu, 0.1 * mu, wins.size(), std::max(1.0, dof), rho);
    if (prof.convex) sd = std::max(sd, prof.sd);
    profile_flat = !prof.convex;
    // Stage 1's uncertainty, which the replays take as exact: a robot pressed against the object
    // pushes with about m s / tau, so mu scales with s / tau and inherits its relative sd (s and
    // tau taken as independent; stage 1 does not keep their covariance).
    const double rel_s = cal.speed_mps.sd.value_or(0) / *cal.speed_mps.value;
    const double rel_tau = cal.response_time_s.sd.value_or(0) / *cal.response_time_s.value;
    sd = std::hypot(sd, mu * std::hypot(rel_s, rel_tau));
    ok = std::isfinite(sd);
  }
  set_status(cal.ground_friction, mu, sd, ok, ok ? 1.0 : 0.0, 1.0, 1e-3, 10.0, opt.max_rel_sd, "ground_friction",
             res.messages);
  if (profile_flat && cal.ground_friction.value) {
    cal.ground_friction.value.reset();
    cal.ground_friction.sd.reset();
    fail(fmt::format("the cost is not convex within +-10 % of mu = {:.3g} (flat: the pushes do not tell frictions "
                     "apart)", mu));
  }
  cal.object_samples = long(nres / 3);
  cal.object_residual_rms_m = std::sqrt(2 * cost / double(nres));
  for (std::size_t i = 0; i < wins.size(); ++i) {
    const auto& w = wins[i];
    const auto& rr = cache.at(i, mu);
    const auto& r = rr.r;
    const auto& sim = rr.sim;
    for (std::size_t k = 0; k < w.t_rec.size(); ++k) {
      res.object_t_s.push_back(w.t_rec[k]);
      res.object_x_m.push_back(w.rec[k].x_m - w.rec_settle.x_m);
      res.object_y_m.push_back(w.rec[k].y_m - w.rec_settle.y_m);
      res.sim_x_m.push_back(k < sim.size() ? sim[k].x_m - sim[0].x_m + (w.rec[0].x_m - w.rec_settle.x_m) : NAN);
      res.sim_y_m.push_back(k < sim.size() ? sim[k].y_m - sim[0].y_m + (w.rec[0].y_m - w.rec_settle.y_m) : NAN);
      res.object_residuals_m.push_back(r[3 * k]);
      res.object_residuals_m.push_back(r[3 * k + 1]);
    }
  }
  res.object_replays = cache.replays();
  res.object_windows = long(wins.size());
}

// The simulator set up like the rig of the recording, in lights mode with the fitted robot
// parameters (the object's friction too when it was identified), no heading noise.
Scenario rig_scenario(const Recording& rec, const Scenario& base, const Calibration& cal) {
  Scenario s = base;
  use_recorded_rig(rec, s);
  if (cal.speed_mps.value) s.kilobot.speed_mps = *cal.speed_mps.value;
  if (cal.response_time_s.value) s.kilobot.response_time_s = *cal.response_time_s.value;
  if (cal.ground_friction.value) s.physics.object_ground_friction = *cal.ground_friction.value;
  s.kilobot.heading_noise_rad = 0;
  s.noise.brownian_force_N = 0;
  return s;
}

void replay_recording(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks,
                      double replay_s, FitResult& res) {
  Replay& out = res.replay;
  if (rec.robots.empty() || rec.lights.empty()) return;
  Scenario s = rig_scenario(rec, base, res.calibration);
  const double t0 = rec.robots.front().t_s;
  const bool with_object = !rec.object.empty() && base.object.kind == ObjectKind::rectangle;
  if (with_object) {
    Pose o;
    object_at(rec.object, t0, o);
    s.object.x_m = o.x_m;
    s.object.y_m = o.y_m;
    s.object.theta_rad = o.theta_rad;
    s.physics.object_contact = ObjectContact::coulomb;
  } else {
    s.object.kind = ObjectKind::none;
  }
  std::vector<Vec2> starts;
  std::vector<const Track*> trs;
  for (const auto& [id, tr] : tracks) {
    Vec2 p;
    if (!track_at(tr, t0, 0.2, p)) continue;
    out.ids.push_back(id);
    starts.push_back(p);
    trs.push_back(&tr);
  }
  if (starts.empty()) return;
  for (const auto& d : rec.robots)
    if (d.t_s <= t0 + replay_s + 1e-9 && (out.t_s.empty() || d.t_s > out.t_s.back())) out.t_s.push_back(d.t_s);
  const std::size_t nr = starts.size(), nf = out.t_s.size();
  auto nan_grid = [&] { return std::vector<std::vector<double>>(nr, std::vector<double>(nf, NAN)); };
  out.rec_x_m = nan_grid();
  out.rec_y_m = nan_grid();
  out.sim_x_m = nan_grid();
  out.sim_y_m = nan_grid();
  out.rms_m.assign(nf, NAN);
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t k = 0; k < nf; ++k) {
      const auto& tr = *trs[i];
      auto it = std::lower_bound(tr.t.begin(), tr.t.end(), out.t_s[k]);
      if (it != tr.t.end() && *it == out.t_s[k]) {
        const std::size_t j = std::size_t(it - tr.t.begin());
        out.rec_x_m[i][k] = tr.x[j];
        out.rec_y_m[i][k] = tr.y[j];
      }
    }
  s.kilobot.program_masks = {double(mask_at(rec.lights, t0))};
  s.kilobot.program_period_s = 1e9;
  try {
    World world(s, starts, {});
    const double dt = s.physics.dt_s;
    std::size_t li = 0;
    while (li < rec.lights.size() && rec.lights[li].t_s <= t0) ++li;
    for (std::size_t k = 0; k < nf;) {
      const double t = t0 + world.time_s();
      if (out.t_s[k] <= t + 0.5 * dt) {
        const auto pos = world.robot_positions();
        double ss = 0;
        long n = 0;
        for (std::size_t i = 0; i < nr; ++i) {
          out.sim_x_m[i][k] = pos[i].x;
          out.sim_y_m[i][k] = pos[i].y;
          if (std::isfinite(out.rec_x_m[i][k])) {
            ss += std::pow(pos[i].x - out.rec_x_m[i][k], 2) + std::pow(pos[i].y - out.rec_y_m[i][k], 2);
            ++n;
          }
        }
        if (n > 0) out.rms_m[k] = std::sqrt(ss / double(n));
        ++k;
        continue;
      }
      // Lights recorded at t act from the step that starts at t, as in the recorded run.
      while (li < rec.lights.size() && rec.lights[li].t_s <= t + dt + 1e-9) world.set_light_override(int(rec.lights[li++].mask));
      world.step();
    }
  } catch (const Error& e) {
    out.error = e.what();
  }
}

}  // namespace

FitResult fit_recording(const Recording& rec, const Scenario& base, const FitOptions& opt) {
  FitResult res;
  auto& cal = res.calibration;
  long dropped = 0;
  const auto tracks = clean_tracks(rec, opt.outlier_m, dropped);
  if (!rec.robots.empty()) cal.time_span_s = rec.robots.back().t_s - rec.robots.front().t_s;
  Stage1Data d = select_segments(rec, base, tracks, opt);
  cal.samples = d.samples;
  cal.segments = long(d.costs.size());
  if (d.samples < opt.min_samples || long(d.costs.size()) < opt.min_segments)
    throw Error(fmt::format(
        "too few free-motion samples to identify speed_mps and response_time_s: {} samples in {} segments (need at "
        "least {} samples in {} segments). Free motion is a robot away from the walls, the other robots and the "
        "object, from {} s before to {} s after a light change that follows a light phase of at least {} s.",
        d.samples, d.costs.size(), opt.min_samples, opt.min_segments, opt.pre_s, opt.window_s, opt.min_prev_phase_s));

  // Multi-start over tau, no loss; then Huber at huber_k residual sds.
  Stage1Fit best;
  best.cost = INFINITY;
  for (double tau0 : {0.1, 0.4, 1.5, 5.0}) {
    Stage1Fit f = solve_stage1(d, 0.01, tau0, 0, false);
    if (f.cost < best.cost) best = f;
  }
  const double N = 2.0 * double(d.samples), P = 2.0 + 2.0 * double(d.costs.size());
  const double sigma = std::sqrt(2 * best.cost / std::max(1.0, N - P));
  Stage1Fit f = solve_stage1(d, best.s, best.tau, opt.huber_k * sigma, true);
  const double jmax = std::max(f.jtj_s, f.jtj_tau);
  set_status(cal.speed_mps, f.s, f.sd_s, f.cov_ok, f.jtj_s, jmax, 1e-5, 1.0, opt.max_rel_sd, "speed_mps", res.messages);
  set_status(cal.response_time_s, f.tau, f.sd_tau, f.cov_ok, f.jtj_tau, jmax, 0.01, 30.0, opt.max_rel_sd,
             "response_time_s", res.messages);

  // Residuals and model curves for the report.
  double ss = 0;
  for (std::size_t i = 0; i < d.costs.size(); ++i) {
    const auto& c = d.costs[i];
    std::vector<double> r(2 * c.t.size());
    c(&f.s, &f.tau, r.data());
    auto& sg = d.segs[i];
    for (std::size_t k = 0; k < c.t.size(); ++k) {
      res.residuals_m.push_back(r[2 * k]);
      res.residuals_m.push_back(r[2 * k + 1]);
      ss += r[2 * k] * r[2 * k] + r[2 * k + 1] * r[2 * k + 1];
      sg.model_x_m.push_back(sg.x_m[k] - r[2 * k]);
      sg.model_y_m.push_back(sg.y_m[k] - r[2 * k + 1]);
    }
  }
  cal.residual_rms_m = std::sqrt(ss / std::max(1.0, N));
  res.segments = std::move(d.segs);

  cal.has_object = !rec.object.empty();
  if (cal.has_object && opt.fit_object) stage2(rec, base, tracks, opt, res);
  else if (cal.has_object) cal.ground_friction.status = "not fitted";
  if (opt.replay_s > 0) replay_recording(rec, base, tracks, opt.replay_s, res);
  return res;
}

}  // namespace gs::fit
