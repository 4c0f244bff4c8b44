// SPDX-License-Identifier: MIT
#include "fit/object_stage.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/world.h"
#include "fit/fitted_value.h"
#include "fit/friction_bracket.h"
#include "fit/parallel_for.h"

namespace gs::fit::detail {
namespace {

struct PushWindow {
  double t0, t1;
  std::vector<Vec2> starts, vels;
  Pose obj0;
  std::vector<double> t_rec;                        // recorded object sample times after settle
  std::vector<Pose> rec;                            // recorded object poses at t_rec
  Pose rec_settle;                                  // recorded pose at t0 + settle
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

}  // namespace

void fit_object(const Recording& rec, const Scenario& base, const std::map<int, Track>& tracks, const FitOptions& opt,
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
    if (std::hypot(mb.x_m - ma.x_m, mb.y_m - ma.y_m) + rp.half_l * std::abs(mb.theta_rad - ma.theta_rad) <
        opt.min_push_m)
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
        if (rect_distance(w.obj0, rp.half_l, s.object.width_m / 2, starts[i]) - rr < link)
          in[i] = 1, queue.push_back(i);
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
  if (wins.empty())
    return fail(fmt::format("the object never moved more than {} m in a {} s window (no pushing segments)",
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
    ceres::LossFunction* loss =
        sigma2 > 0 ? new ceres::HuberLoss(opt.huber_k * sigma2 * std::sqrt(double(n))) : nullptr;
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
  if (profile_flat)
    fail(
        fmt::format("the cost is not convex within +-10 % of mu = {:.3g} (flat: the pushes do not tell frictions "
                    "apart)",
                    mu));
  else
    set_status(cal.ground_friction, mu, sd, ok, ok ? 1.0 : 0.0, 1.0, 1e-3, 10.0, opt.max_rel_sd, "ground_friction",
               res.messages);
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

}  // namespace gs::fit::detail
