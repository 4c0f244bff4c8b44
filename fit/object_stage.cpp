// SPDX-License-Identifier: MIT
#include "fit/object_stage.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fit/fitted_value.h"
#include "fit/friction_bracket.h"
#include "fit/parallel_for.h"
#include "fit/push_windows.h"
#include "fit/replay_cache.h"

namespace gs::fit::detail {
namespace {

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

// Where Ceres starts: contacts make the cost rough in mu (it changes by 0.1-0.3 % between nearby
// frictions as a contact is resolved a step earlier or later; fit/README.md, "The fit", 2), so a
// local solver needs a start near the minimum. fit/friction_bracket.h brackets it on a coarse
// lattice and refines it by a parabola, from the plain costs of the cached replays.
FrictionStart start_friction(ReplayCache& cache) {
  return bracket_friction([&](const std::vector<double>& mus) {
    cache.prepare(mus);
    std::vector<double> c;
    for (double m : mus) c.push_back(cache.cost(m));
    return c;
  });
}

// One residual block per window on the friction *mu, bounded to [1e-3, 10]. Huber per window, as
// in stage 1: a window whose replay went its own way (a contact the replay resolved differently)
// is down-weighted beyond huber_k residual sds of the start's cost (start_cost / dof per residual).
void add_window_costs(ceres::Problem& problem, ReplayCache& cache, const std::vector<PushWindow>& wins,
                      double start_cost, double dof, double huber_k, double* mu) {
  const double sigma2 = std::sqrt(start_cost / dof);
  for (std::size_t i = 0; i < wins.size(); ++i) {
    const int n = int(3 * wins[i].t_rec.size());
    ceres::LossFunction* loss = sigma2 > 0 ? new ceres::HuberLoss(huber_k * sigma2 * std::sqrt(double(n))) : nullptr;
    problem.AddResidualBlock(new WindowCost(&cache, i, n), loss, mu);
  }
  problem.SetParameterLowerBound(mu, 0, 1e-3);
  problem.SetParameterUpperBound(mu, 0, 10.0);
}

// Runs Ceres on the problem of add_window_costs, from the start in the parameter.
void solve_friction(ceres::Problem& problem) {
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
}

// The lag-1 autocorrelation of the residuals within windows at mu (each component against its
// own previous sample), clamped to [0, 0.98]. The displacement residuals of one window are
// correlated in time (a model error accumulates), so the white-noise covariance is too
// optimistic: the sds below are inflated by the AR(1) factor (1 + rho) / (1 - rho).
double residual_autocorrelation(ReplayCache& cache, double mu) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < cache.windows(); ++i) {
    const auto& r = cache.at(i, mu).r;
    for (std::size_t k = 0; k < r.size(); ++k) {
      den += r[k] * r[k];
      if (k >= 3) num += r[k] * r[k - 3];
    }
  }
  return den > 0 ? std::clamp(num / den, 0.0, 0.98) : 0.0;
}

// The cluster-robust (sandwich) sd of mu with the windows as clusters, from the Jacobian at the
// difference step: the residuals of one window share the replay's start state, so they are not
// independent. None with fewer than two windows or a zero Jacobian.
std::optional<double> sandwich_sd(ReplayCache& cache, double mu) {
  const double h = cache.step(mu);
  cache.prepare({mu, mu + h, mu - h});
  double jj = 0, gg = 0;
  for (std::size_t i = 0; i < cache.windows(); ++i) {
    const auto &r0 = cache.at(i, mu).r, &rp1 = cache.at(i, mu + h).r, &rm1 = cache.at(i, mu - h).r;
    double g = 0;
    for (std::size_t k = 0; k < r0.size(); ++k) {
      const double j = (rp1[k] - rm1[k]) / (2 * h);
      jj += j * j;
      g += j * r0[k];
    }
    gg += g * g;
  }
  const double G = double(cache.windows());
  if (jj > 0 && G > 1) return std::sqrt(G / (G - 1) * gg) / jj;
  return std::nullopt;
}

// The sd of mu from the plain cost S (sum of squared residuals) at mu and mu +- d rather than from
// the Jacobian at the difference step: the curvature H = S''/2 stands for J^T J, and the sd is the
// larger of the white-noise estimate sigma^2 / H (sigma^2 = S / dof, inflated by the residuals'
// AR(1) factor) and the cluster-robust one with the windows as clusters, whose per-window
// gradients J_w^T r_w are (S_w(mu + d) - S_w(mu - d)) / 4d. Not convex (H <= 0): no sd.
//
// Why: contacts make single residuals jump with mu, so at the difference step the Jacobian is
// steep and noisy while the summed cost changes slowly. On the dense-pack bench (fit/fit_bench.cpp)
// J^T J was 15x the cost's half curvature over +-10 % of mu, and the local sds (about 1 %) did not
// cover the errors of 1.4-2 % between tracking-noise seeds.
struct ProfileSd {
  bool convex = false;
  double sd = NAN;
};
ProfileSd profile_sd(ReplayCache& cache, double mu, double d, double dof, double rho) {
  cache.prepare({mu - d, mu, mu + d});
  const double s0 = cache.cost(mu), sp = cache.cost(mu + d), sm = cache.cost(mu - d);
  const double H = 0.5 * (sp - 2 * s0 + sm) / (d * d);
  if (!(H > 0)) return {};
  const double var_white = s0 / dof / H * (1 + rho) / (1 - rho);
  double gg = 0;
  for (std::size_t w = 0; w < cache.windows(); ++w) {
    const double g = (cache.window_cost(w, mu + d) - cache.window_cost(w, mu - d)) / (4 * d);
    gg += g * g;
  }
  const double G = double(cache.windows());
  const double var_cluster = G > 1 ? G / (G - 1) * gg / (H * H) : 0.0;
  return {true, std::sqrt(std::max(var_white, var_cluster))};
}

// The friction's sd: the largest of the DENSE_SVD covariance (scaled by the residual variance
// 2 cost / dof and the AR(1) factor), the sandwich sd and the profile's sds over +-10 % of mu,
// with stage 1's uncertainty added in quadrature.
struct FrictionSd {
  bool ok = false;            ///< the covariance was computed and the sd is finite
  double sd = NAN;            ///< friction sd (dimensionless)
  bool profile_flat = false;  ///< the cost is not convex within +-10 % of mu
};
FrictionSd friction_sd(ceres::Problem& problem, ReplayCache& cache, double& mu, double cost, double dof,
                       const Calibration& cal) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = 1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{&mu, &mu}};
  FrictionSd out;
  if (!cov.Compute(blocks, &problem)) return out;
  double v;
  cov.GetCovarianceBlock(&mu, &mu, &v);
  const double rho = residual_autocorrelation(cache, mu);
  double sd = std::sqrt(v * 2 * cost / dof * (1 + rho) / (1 - rho));
  if (const auto s = sandwich_sd(cache, mu)) sd = std::max(sd, *s);
  const ProfileSd prof = profile_sd(cache, mu, 0.1 * mu, dof, rho);
  if (prof.convex) sd = std::max(sd, prof.sd);
  out.profile_flat = !prof.convex;
  // Stage 1's uncertainty, which the replays take as exact: a robot pressed against the object
  // pushes with about m s / tau, so mu scales with s / tau and inherits its relative sd (s and
  // tau taken as independent; stage 1 does not keep their covariance).
  const double rel_s = cal.speed_mps.sd.value_or(0) / *cal.speed_mps.value;
  const double rel_tau = cal.response_time_s.sd.value_or(0) / *cal.response_time_s.value;
  out.sd = std::hypot(sd, mu * std::hypot(rel_s, rel_tau));
  out.ok = std::isfinite(out.sd);
  return out;
}

// The recorded and replayed object displacements of every window at the fitted mu, and its
// residuals, for the report (FitResult's object_* and sim_* columns).
void add_replayed_object(const std::vector<PushWindow>& wins, ReplayCache& cache, double mu, FitResult& res) {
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
}

}  // namespace

void fit_object(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
                FitResult& res) {
  auto& cal = res.calibration;
  auto fail = [&](const std::string& why) {
    cal.ground_friction.status = "not identifiable: " + why;
    res.messages.push_back("ground_friction not identifiable: " + why);
  };
  if (!cal.speed_mps.value || !cal.response_time_s.value) return fail("the robot parameters were not identified");
  if (base.object.kind == ObjectKind::none)
    return fail("the base scenario has no object to replay (pass --scenario with the recording's object)");
  // A hinged door is replayed on its pivot (fit/README.md, "The fit", 2), but its pushes do not
  // pin a friction: a pack pressed against a door turns it through many contacts at once, and how
  // far it turns depends on the heading noise the deterministic replays leave out (on the virtual
  // rig's closed-loop rig-door with a Coulomb friction of 0.2: 0.475 (sd 0.025) without it, 0.32
  // (sd 0.075) with one draw of it).
  if (base.object.kind == ObjectKind::door)
    return fail(
        "a hinged door's pushes do not tell frictions apart: how far the pack turns it depends on the robots' "
        "heading noise, which the replays leave out");
  const WindowReplay rp = window_replay(rec, base, cal, opt.settle_s);
  const std::vector<PushWindow> wins = pushing_windows(rec, tracks, rp, opt);
  if (wins.empty())
    return fail(fmt::format("the object never moved more than {} m in a {} s window (no pushing segments)",
                            opt.min_push_m, opt.push_window_s));

  ReplayCache cache(rp, wins, opt.jobs > 0 ? opt.jobs : default_jobs(), opt.step_rel);
  const FrictionStart start = start_friction(cache);
  long nres = 0;
  for (const auto& w : wins) nres += long(3 * w.t_rec.size());
  const double dof = std::max(1.0, double(nres) - 1.0 - 3.0 * double(wins.size()));  // offsets projected out
  double mu = start.mu;
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  add_window_costs(problem, cache, wins, start.cost, dof, opt.huber_k, &mu);
  solve_friction(problem);
  if (cache.cost(mu) > start.cost) mu = start.mu;  // never worse than the bracket (plain, not robust, cost)
  const double cost = 0.5 * cache.cost(mu);

  const FrictionSd sd = friction_sd(problem, cache, mu, cost, dof, cal);
  if (sd.profile_flat)
    fail(
        fmt::format("the cost is not convex within +-10 % of mu = {:.3g} (flat: the pushes do not tell frictions "
                    "apart)",
                    mu));
  else
    set_status(cal.ground_friction, mu, sd.sd, sd.ok, sd.ok ? 1.0 : 0.0, 1.0, 1e-3, 10.0, opt.max_rel_sd,
               "ground_friction", res.messages);
  cal.object_samples = long(nres / 3);
  cal.object_residual_rms_m = std::sqrt(2 * cost / double(nres));
  add_replayed_object(wins, cache, mu, res);
  res.object_replays = cache.replays();
  res.object_windows = long(wins.size());
}

}  // namespace gs::fit::detail
