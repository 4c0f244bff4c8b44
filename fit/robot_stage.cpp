// SPDX-License-Identifier: MIT
#include "fit/robot_stage.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/kilobot.h"
#include "fit/fitted_value.h"
#include "fit/innovations.h"
#include "fit/parallel_for.h"

namespace gs::fit::detail {
namespace {

// One segment's residuals (its start position and start velocity projected out), templated for
// autodiff. A segment is a stretch of one robot's free motion (away from walls, robots and the
// object), at most FitOptions::free_window_s long, through any number of light changes.
//
// The model is the simulator's own discrete dynamics (core/kilobot.h, Box2D's semi-implicit Euler
// with the kilobot damping): per step of dt, v_{k+1} = a v_k + (1 - a) s h_k with a = exp(-dt/tau)
// and x_{k+1} = x_k + dt v_{k+1}, h_k the heading toward the lit lights from the robot's position.
// Over m steps with a constant heading h, v / s goes from u to h + (u - h) a^m and the position
// moves s [h m dt + (u - h) c (1 - a^m)], c = dt a / (1 - a) = dt / (exp(dt / tau) - 1): that is
// tau - dt / 2 + O(dt^2 / tau), so the continuous first-order response (c = tau) reads tau about
// half a step short. The segment is integrated over its knots (the recorded times and every light
// change), a^m = exp(-L / tau) for an interval of length L, with the heading of each interval
// taken at the recorded position at its start (a robot's heading turns as it moves: the lights
// are a few metres away) under the mask in force in it.
//
// The velocity at the segment's first sample is unknown (the robot may just have left a wall or
// another robot, and a closed loop switches the lights every second or so, so no light phase is
// long enough to reach steady motion). The dynamics are linear in v, so a start velocity v0 adds
// v0 c (1 - exp(-t / tau)) to the position at time t from the start, whatever the headings: the
// model is integrated from rest, and the start position and start velocity are projected out per
// axis by least squares on {1, c (1 - exp(-t / tau))}. No minimum light phase is needed.
struct SegmentCost {
  std::vector<double> t, ox, oy;  // t from the first sample; observations centred on their mean
  double dt = 0;                  // simulator step, s (0: the continuous first-order response)
  // A light-change segment (select_change_segments) starts from the previous phase's transient
  // instead of a projected start velocity: that phase started from steady motion along dpp and
  // lasted T0; the first sample is t_first from the change.
  bool steady_start = false;
  Vec2 dpp, d0;
  double T0 = 0, t_first = 0;
  // knots after the first sample: interval length, its heading, the sample ending it (-1: a change)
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
    T ux(0.0), uy(0.0), gx(0.0), gy(0.0);  // from rest: the start velocity is projected out below
    if (steady_start) {
      const T e0 = exp(-(t_first + T0) / tau[0]);
      ux = d0.x + (dpp.x - d0.x) * e0;
      uy = d0.y + (dpp.y - d0.y) * e0;
    }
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
    // Centre the model and the start-velocity response g_k = c (1 - exp(-t_k / tau)).
    if (steady_start) return centre(r);
    T mx(0.0), my(0.0), mg(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      mx += r[2 * k];
      my += r[2 * k + 1];
      mg += c * (1.0 - exp(-t[k] / tau[0]));
    }
    mx /= double(n);
    my /= double(n);
    mg /= double(n);
    T sgg(0.0), sxg(0.0), syg(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const T g = c * (1.0 - exp(-t[k] / tau[0])) - mg;
      r[2 * k] = ox[k] - (r[2 * k] - mx);
      r[2 * k + 1] = oy[k] - (r[2 * k + 1] - my);
      sgg += g * g;
      sxg += r[2 * k] * g;
      syg += r[2 * k + 1] * g;
    }
    const T bx = sxg / sgg, by = syg / sgg;
    for (std::size_t k = 0; k < n; ++k) {
      const T g = c * (1.0 - exp(-t[k] / tau[0])) - mg;
      r[2 * k] -= bx * g;
      r[2 * k + 1] -= by * g;
    }
    return true;
  }

  // Residuals with only the start position projected out (the model centred on the observations).
  template <class T>
  bool centre(T* r) const {
    const std::size_t n = t.size();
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
  /// Offsets projected out: start position (2), and start velocity (2) unless steady_start.
  double projected() const { return steady_start ? 2.0 : 4.0; }
};

struct Stage1Data {
  std::vector<SegmentCost> costs;
  std::vector<Segment> segs;
  long samples = 0;
  double projected = 0;  // offsets projected out, over all segments
};

// The gaps a sample needs to count as free motion, m, beyond the robot's own radius.
struct Clearances {
  double wall_m, robot_m, object_m;
};

// Whether a robot's sample is away from the walls, the other robots (interpolated) and the
// object: the spatial test of both kinds of segment.
struct FreeSpace {
  FreeSpace(const Recording& recording, const Scenario& base, const std::map<int, Track>& robot_tracks)
      : rec(recording),
        tracks(robot_tracks),
        half_l_m((rec.rig.object_length_m > 0 ? rec.rig.object_length_m : base.object.length_m) / 2),
        half_w_m((rec.rig.object_width_m > 0 ? rec.rig.object_width_m : base.object.width_m) / 2) {}

  const Recording& rec;
  const std::map<int, Track>& tracks;
  double half_l_m, half_w_m;  // the object's half length and width (rig.toml, else the scenario's)

  bool is_free(int id, double t, Vec2 p, const Clearances& c) const {
    const double r = rec.rig.robot_radius_m, W = rec.rig.rig.table_width_m, H = rec.rig.rig.table_height_m;
    const double wc = r + c.wall_m;
    if (p.x < wc || p.y < wc || p.x > W - wc || p.y > H - wc) return false;
    const double rc = 2 * r + c.robot_m;
    for (const auto& [j, tj] : tracks) {
      if (j == id) continue;
      Vec2 q;
      if (track_at(tj, t, 1.0, q) && std::hypot(q.x - p.x, q.y - p.y) < rc) return false;
    }
    if (!rec.object.empty()) {
      Pose o;
      if (object_at(rec.object, t, o) && rect_distance(o, half_l_m, half_w_m, p) < r + c.object_m) return false;
    }
    return true;
  }
};

// The parts selected on threads, joined in order.
Stage1Data join(std::vector<Stage1Data>& parts) {
  Stage1Data d;
  for (auto& q : parts) {
    d.samples += q.samples;
    d.projected += q.projected;
    for (auto& x : q.costs) d.costs.push_back(std::move(x));
    for (auto& x : q.segs) d.segs.push_back(std::move(x));
  }
  return d;
}

Stage1Data select_change_segments(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks,
                                  const FitOptions& opt) {
  const auto& rig = rec.rig;
  const auto lights = kilobot::light_positions(rig.rig);
  const double hz = rig.camera_hz;
  const double t_last = rec.robots.empty() ? 0 : rec.robots.back().t_s;

  const FreeSpace free_space(rec, base, tracks);
  const Clearances clear{opt.wall_clearance_m, opt.robot_clearance_m, opt.object_clearance_m};
  auto is_free = [&](int id, double t, Vec2 p) { return free_space.is_free(id, t, p, clear); };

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
      sc.steady_start = true;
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
      sc.t_first = tr.t[a] - ch.t_s;
      for (std::size_t k = a; k < b; ++k) {
        sc.t.push_back(tr.t[k] - tr.t[a]);
        sc.ox.push_back(tr.x[k] - mx);
        sc.oy.push_back(tr.y[k] - my);
        sg.t_s.push_back(tr.t[k]);
        sg.x_m.push_back(tr.x[k]);
        sg.y_m.push_back(tr.y[k]);
      }
      d.samples += long(b - a);
      d.projected += sc.projected();
      d.costs.push_back(std::move(sc));
      d.segs.push_back(std::move(sg));
    }
  });
  return join(parts);
}

Stage1Data select_free_segments(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks,
                                const FitOptions& opt) {
  const auto& rig = rec.rig;
  const auto lights = kilobot::light_positions(rig.rig);
  const double dt = opt.sim_dt_s > 0 ? opt.sim_dt_s : base.physics.dt_s;
  std::vector<double> change_t;  // the times at which the mask changes
  for (std::size_t c = 1; c < rec.lights.size(); ++c)
    if (rec.lights[c].mask != rec.lights[c - 1].mask) change_t.push_back(rec.lights[c].t_s);

  const FreeSpace free_space(rec, base, tracks);
  const Clearances clear{opt.free_clearance_m, opt.free_clearance_m, opt.object_clearance_m};
  auto is_free = [&](int id, double t, Vec2 p) { return free_space.is_free(id, t, p, clear); };

  // One segment from samples [a, b) of a track.
  auto make_segment = [&](int id, const Track& tr, std::size_t a, std::size_t b, Stage1Data& d) {
    const double t0 = tr.t[a];
    SegmentCost sc;
    sc.dt = dt;
    Segment sg;
    sg.id = id;
    sg.mask_before = mask_at(rec.lights, t0);
    sg.mask_after = mask_at(rec.lights, tr.t[b - 1]);
    sg.t_change_s = t0;
    bool lit = false;
    auto ci = std::upper_bound(change_t.begin(), change_t.end(), t0);
    if (ci != change_t.end() && *ci < tr.t[b - 1]) sg.t_change_s = *ci;
    double tp = 0;
    Vec2 pp{tr.x[a], tr.y[a]};
    auto knot = [&](double tk, Vec2 pk, int sample) {
      const unsigned m = mask_at(rec.lights, t0 + 0.5 * (tp + tk));  // every change is a knot
      lit = lit || m != 0;
      sc.L.push_back(tk - tp);
      sc.h.push_back(kilobot::light_direction(lights, pp, m));
      sc.sample.push_back(sample);
      tp = tk;
      pp = pk;
    };
    for (std::size_t k = a + 1; k < b; ++k) {
      const double tk = tr.t[k] - t0;
      const Vec2 pk{tr.x[k], tr.y[k]};
      for (; ci != change_t.end() && *ci - t0 < tk; ++ci) {  // changes inside (tp, tk)
        const double tc = *ci - t0;
        if (tc <= tp) continue;
        knot(tc, pp + ((tc - tp) / (tk - tp)) * (pk - pp), -1);
      }
      knot(tk, pk, int(k - a));
    }
    if (!lit) return;  // lights off throughout: the robot only stops, nothing to fit
    double mx = 0, my = 0;
    for (std::size_t k = a; k < b; ++k) {
      mx += tr.x[k];
      my += tr.y[k];
    }
    mx /= double(b - a);
    my /= double(b - a);
    for (std::size_t k = a; k < b; ++k) {
      sc.t.push_back(tr.t[k] - t0);
      sc.ox.push_back(tr.x[k] - mx);
      sc.oy.push_back(tr.y[k] - my);
      sg.t_s.push_back(tr.t[k]);
      sg.x_m.push_back(tr.x[k]);
      sg.y_m.push_back(tr.y[k]);
    }
    d.samples += long(b - a);
    d.projected += sc.projected();
    d.costs.push_back(std::move(sc));
    d.segs.push_back(std::move(sg));
  };

  // The robots are independent: selected on `jobs` threads, each into its own part, the parts
  // joined in id order (the same segments in the same order for any thread count).
  std::vector<const std::pair<const int, Track>*> order;
  for (const auto& kv : tracks) order.push_back(&kv);
  std::vector<Stage1Data> parts(order.size());
  parallel_for(order.size(), opt.jobs > 0 ? opt.jobs : default_jobs(), [&](std::size_t i) {
    const int id = order[i]->first;
    const Track& tr = order[i]->second;
    Stage1Data& d = parts[i];
    const std::size_t n = tr.t.size();
    // Free stretches: consecutive free samples, no gap longer than max_gap_s.
    std::size_t k = 0;
    while (k < n) {
      if (!is_free(id, tr.t[k], {tr.x[k], tr.y[k]})) {
        ++k;
        continue;
      }
      std::size_t e = k + 1;
      while (e < n && tr.t[e] - tr.t[e - 1] <= opt.max_gap_s && is_free(id, tr.t[e], {tr.x[e], tr.y[e]})) ++e;
      // [k, e) is free: cut into segments of at most free_window_s, of about equal length.
      const double len = tr.t[e - 1] - tr.t[k];
      const int pieces = std::max(1, int(std::ceil(len / opt.free_window_s - 1e-9)));
      const double piece_s = len / pieces;
      std::size_t a = k;
      for (int p = 1; p <= pieces; ++p) {
        std::size_t b = a;
        const double t_end = tr.t[k] + p * piece_s + 1e-9;
        while (b < e && tr.t[b] <= t_end) ++b;
        if (p == pieces) b = e;
        const double span = b > a ? tr.t[b - 1] - tr.t[a] : 0;
        const double expected = span * rig.camera_hz + 1;
        if (span >= opt.min_free_s && b - a >= 8 && double(b - a) >= opt.min_coverage * expected)
          make_segment(id, tr, a, b, d);
        a = b;
      }
      k = e;
    }
  });
  return join(parts);
}

struct Stage1Fit {
  double s = 0.01, tau = 0.5, cost = 0;
  bool cov_ok = false;
  double sd_s = NAN, sd_tau = NAN;
  double jtj_s = 0, jtj_tau = 0;
};

Stage1Fit solve_stage1(const Stage1Data& d, double s0, double tau0, double huber_a_per_res, bool covariance) {
  Stage1Fit f;
  f.s = s0;
  f.tau = tau0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<const ceres::CostFunction*> fns;
  for (const auto& c : d.costs) {
    const int nres = int(2 * c.t.size());
    auto* cf = new ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, 1, 1>(new SegmentCost(c), nres);
    ceres::LossFunction* loss =
        huber_a_per_res > 0 ? new ceres::HuberLoss(huber_a_per_res * std::sqrt(double(nres))) : nullptr;
    problem.AddResidualBlock(cf, loss, &f.s, &f.tau);
    fns.push_back(cf);
  }
  const SpeedResponseSolve sum = solve_speed_response(problem, f.s, f.tau);
  f.cost = sum.final_cost;
  if (!covariance) return f;
  // Diagonal of J^T J: a zero column means that parameter has no effect on the residuals.
  ceres::CRSMatrix J;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &J);
  for (int i = 0; i < J.num_rows; ++i)
    for (int k = J.rows[i]; k < J.rows[i + 1]; ++k) (J.cols[k] == 0 ? f.jtj_s : f.jtj_tau) += J.values[k] * J.values[k];
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{&f.s, &f.s}, {&f.tau, &f.tau}};
  if (cov.Compute(blocks, &problem)) {
    double vs, vt;
    cov.GetCovarianceBlock(&f.s, &f.s, &vs);
    cov.GetCovarianceBlock(&f.tau, &f.tau, &vt);
    const double N = double(sum.num_residuals), P = 2.0 + d.projected;
    const double scale = N > P ? 2.0 * sum.final_cost / (N - P) : NAN;
    f.sd_s = std::sqrt(vs * scale);
    f.sd_tau = std::sqrt(vt * scale);
    f.cov_ok = std::isfinite(f.sd_s) && std::isfinite(f.sd_tau);
  }
  if (f.cov_ok && !d.costs.empty() && !d.costs.front().steady_start) {
    const auto [sw_s, sw_tau] = sandwich_sd(fns, f.s, f.tau, huber_a_per_res);
    if (std::isfinite(sw_s) && std::isfinite(sw_tau)) {
      f.sd_s = std::max(f.sd_s, sw_s);
      f.sd_tau = std::max(f.sd_tau, sw_tau);
    }
  }
  return f;
}

}  // namespace

void fit_robots(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
                FitResult& res) {
  auto& cal = res.calibration;
  // Free stretches (the innovations' fit, honest sds on any light history); light-change segments
  // only when asked for (a slow calibration program: the steady motion before each change pins the
  // start velocity) and the recording has enough of them.
  Stage1Data d = opt.change_segments ? select_change_segments(rec, base, tracks, opt) : Stage1Data{};
  if (d.samples < opt.min_samples || long(d.costs.size()) < opt.min_segments)
    d = select_free_segments(rec, base, tracks, opt);
  cal.samples = d.samples;
  cal.segments = long(d.costs.size());
  if (d.samples < opt.min_samples || long(d.costs.size()) < opt.min_segments)
    throw Error(fmt::format(
        "too few free-motion samples to identify speed_mps and response_time_s: {} samples in {} segments (need at "
        "least {} samples in {} segments). Free motion is a robot under lit lights, at least {} m from the walls and "
        "the other robots and {} m from the object, for at least {} s.",
        d.samples, d.costs.size(), opt.min_samples, opt.min_segments, opt.free_clearance_m, opt.object_clearance_m,
        opt.min_free_s));

  // Multi-start over tau, no loss; then Huber at huber_k residual sds.
  Stage1Fit best;
  best.cost = INFINITY;
  for (double tau0 : {0.1, 0.4, 1.5, 5.0}) {
    Stage1Fit f = solve_stage1(d, 0.01, tau0, 0, false);
    if (f.cost < best.cost) best = f;
  }
  const double N = 2.0 * double(d.samples), P = 2.0 + d.projected;
  const double sigma = std::sqrt(2 * best.cost / std::max(1.0, N - P));
  const bool free_stretches = !d.costs.front().steady_start;
  Stage1Fit f = solve_stage1(d, best.s, best.tau, opt.huber_k * sigma, !free_stretches);
  if (free_stretches) {
    // Free stretches: the positions' fit above is biased in a closed loop and its sds too small;
    // it is the start of the innovations' fit (fit/innovations.h), twice: the noise sds estimated
    // and the gains computed at the last estimate.
    std::vector<FilterSegment> fs;
    for (const auto& c : d.costs) fs.push_back({c.L, c.h, c.sample, c.ox, c.oy});
    const double dt = d.costs.front().dt;
    double s1 = f.s, tau1 = f.tau;
    for (int it = 0; it < 2; ++it) {
      const NoiseModel nm = estimate_noise(fs, s1, tau1, dt);
      const InnovationFit g = fit_innovations(fs, s1, tau1, dt, nm, opt.huber_k);
      s1 = g.s;
      tau1 = g.tau;
      f.s = g.s;
      f.tau = g.tau;
      f.sd_s = g.sd_s;
      f.sd_tau = g.sd_tau;
      f.cov_ok = g.cov_ok;
      f.jtj_s = g.jtj_s;
      f.jtj_tau = g.jtj_tau;
    }
  }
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
}

}  // namespace gs::fit::detail
