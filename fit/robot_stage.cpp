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
#include "fit/parallel_for.h"

namespace gs::fit::detail {
namespace {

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

Stage1Fit solve_stage1(const Stage1Data& d, double s0, double tau0, double huber_a_per_res, bool covariance) {
  Stage1Fit f;
  f.s = s0;
  f.tau = tau0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (const auto& c : d.costs) {
    const int nres = int(2 * c.t.size());
    auto* cf = new ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, 1, 1>(new SegmentCost(c), nres);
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
    for (int k = J.rows[i]; k < J.rows[i + 1]; ++k) (J.cols[k] == 0 ? f.jtj_s : f.jtj_tau) += J.values[k] * J.values[k];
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

}  // namespace

void fit_robots(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
                FitResult& res) {
  auto& cal = res.calibration;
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
}

}  // namespace gs::fit::detail
