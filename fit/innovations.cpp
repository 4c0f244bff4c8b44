// SPDX-License-Identifier: MIT
#include "fit/innovations.h"

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace gs::fit::detail {
namespace {

using Mat4 = Eigen::Matrix4d;
using Mat42 = Eigen::Matrix<double, 4, 2>;
using Mat2 = Eigen::Matrix2d;

// The filter's covariance over one interval of L with heading h: per simulator step
// P' = F P F^T + G Q G^T, F = [I, dt a I; 0, a I], the heading noise (1 - a) s e h_perp entering
// the velocity and dt times it the position. The covariances do not depend on the data.
// At most 64 steps per interval: with a tiny dt (a continuous model) the steps are merged, k of
// them into one of k dt, the noise's variance per merged step k times a step's.
void propagate(Mat4& P, double L, Vec2 h, double dt, double a, double g_sigma) {
  const double steps = std::max(1.0, std::round(L / dt));
  const int m = int(std::min(64.0, steps));
  if (steps > m) {
    const double k = steps / m;
    a = std::pow(a, k);
    g_sigma *= std::sqrt(k);
    dt *= k;
  }
  Mat4 F = Mat4::Identity();
  F(0, 2) = F(1, 3) = dt * a;
  F(2, 2) = F(3, 3) = a;
  const Eigen::Vector2d hp(-h.y, h.x);
  const Mat2 Q = (g_sigma * g_sigma) * hp * hp.transpose();
  Mat4 GQG;
  GQG << dt * dt * Q, dt * Q, dt * Q, Q;
  for (int k = 0; k < m; ++k) P = F * P * F.transpose() + GQG;
}

// The fixed gains of one segment: per sample after the first, the Kalman gain and the whitening
// W = chol(S)^-1 (lower triangular) of its innovation covariance S; log det S for the likelihood.
struct Gains {
  std::vector<Mat42> K;
  std::vector<Mat2> W;
  std::vector<double> logdet;
};

Gains segment_gains(const FilterSegment& sg, double s, double tau, double dt, const NoiseModel& nm) {
  Gains out;
  const double a = std::exp(-dt / tau), g_sigma = (1 - a) * s * nm.heading_sd_rad;
  const double r2 = nm.tracking_sd_m * nm.tracking_sd_m;
  Mat4 P = Mat4::Zero();
  P(0, 0) = P(1, 1) = r2;
  P(2, 2) = P(3, 3) = s * s;  // the start velocity: unknown, about the speed
  for (std::size_t j = 0; j < sg.L.size(); ++j) {
    propagate(P, sg.L[j], sg.h[j], dt, a, g_sigma);
    if (sg.sample[j] < 0) continue;
    Mat2 S = P.topLeftCorner<2, 2>();
    S(0, 0) += r2;
    S(1, 1) += r2;
    const Mat42 K = P.leftCols<2>() * S.inverse();
    Eigen::LLT<Mat2> llt(S);
    const Mat2 Lc = llt.matrixL();
    out.K.push_back(K);
    out.W.push_back(Lc.inverse());
    out.logdet.push_back(2 * std::log(Lc(0, 0) * Lc(1, 1)));
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1;
    P = (Mat4::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose());
  }
  return out;
}

// A segment's whitened innovations for Ceres (autodiff in s and tau), the gains fixed. The mean is
// the closed form over each interval (fit/robot_stage.cpp, SegmentCost): over L with heading h,
// x += s h L + (v - s h) c (1 - A), v = s h + (v - s h) A, A = exp(-L / tau),
// c = dt / (exp(dt / tau) - 1); at each sample the innovation e = z - x updates the state by K e.
struct InnovationCost {
  const FilterSegment* seg;
  Gains gains;
  double dt;

  template <class T>
  bool operator()(const T* s, const T* tau, T* r) const {
    using std::exp;
    using std::expm1;
    const FilterSegment& sg = *seg;
    const T c = dt / expm1(dt / tau[0]);
    const Vec2 h0 = sg.h.empty() ? Vec2{} : sg.h.front();
    T x(sg.ox[0]), y(sg.oy[0]), vx = s[0] * h0.x, vy = s[0] * h0.y;
    std::size_t i = 0;
    for (std::size_t j = 0; j < sg.L.size(); ++j) {
      const T A = exp(-sg.L[j] / tau[0]);
      const T f = c * (1.0 - A);
      const T hx = s[0] * sg.h[j].x, hy = s[0] * sg.h[j].y;
      x += hx * sg.L[j] + (vx - hx) * f;
      y += hy * sg.L[j] + (vy - hy) * f;
      vx = hx + (vx - hx) * A;
      vy = hy + (vy - hy) * A;
      const int k = sg.sample[j];
      if (k < 0) continue;
      const T ex = sg.ox[std::size_t(k)] - x, ey = sg.oy[std::size_t(k)] - y;
      const Mat2& W = gains.W[i];
      const Mat42& K = gains.K[i];
      r[2 * i] = W(0, 0) * ex;
      r[2 * i + 1] = W(1, 0) * ex + W(1, 1) * ey;
      x += K(0, 0) * ex + K(0, 1) * ey;
      y += K(1, 0) * ex + K(1, 1) * ey;
      vx += K(2, 0) * ex + K(2, 1) * ey;
      vy += K(3, 0) * ex + K(3, 1) * ey;
      ++i;
    }
    return true;
  }
};

int innovations_of(const FilterSegment& sg) {
  return int(std::count_if(sg.sample.begin(), sg.sample.end(), [](int k) { return k >= 0; }));
}

}  // namespace

double innovation_loglik(const std::vector<FilterSegment>& segs, double s, double tau, double dt_s,
                         const NoiseModel& noise) {
  double ll = 0;
  std::vector<double> r;
  for (const auto& sg : segs) {
    InnovationCost cost{&sg, segment_gains(sg, s, tau, dt_s, noise), dt_s};
    r.assign(2 * cost.gains.K.size(), 0);
    cost(&s, &tau, r.data());
    for (std::size_t i = 0; i < cost.gains.K.size(); ++i)
      ll -= 0.5 * (r[2 * i] * r[2 * i] + r[2 * i + 1] * r[2 * i + 1] + cost.gains.logdet[i]);
  }
  return ll;
}

NoiseModel estimate_noise(const std::vector<FilterSegment>& segs, double s, double tau, double dt_s, long max_samples) {
  long total = 0;
  for (const auto& sg : segs) total += long(sg.ox.size());
  const std::size_t stride = std::size_t(std::max(1L, (total + max_samples - 1) / std::max(1L, max_samples)));
  std::vector<FilterSegment> sub;
  for (std::size_t i = 0; i < segs.size(); i += stride) sub.push_back(segs[i]);
  NoiseModel nm;
  // Golden-section search for the maximum of f over [lo, hi] (log scale).
  auto golden = [](auto f, double lo, double hi) {
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
    for (int it = 0; it < 18; ++it) {
      if (fc > fd) {
        b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
      } else {
        a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
      }
    }
    return 0.5 * (a + b);
  };
  // The maximum-likelihood value of one noise sd, the other held, searched on a log scale.
  auto best_sd = [&](double NoiseModel::*sd, double lo, double hi) {
    return std::exp(golden(
        [&](double log_sd) {
          NoiseModel q = nm;
          q.*sd = std::exp(log_sd);
          return innovation_loglik(sub, s, tau, dt_s, q);
        },
        std::log(lo), std::log(hi)));
  };
  for (int round = 0; round < 2; ++round) {
    nm.tracking_sd_m = best_sd(&NoiseModel::tracking_sd_m, 1e-6, 0.02);
    nm.heading_sd_rad = best_sd(&NoiseModel::heading_sd_rad, 1e-4, 1.0);
  }
  return nm;
}

std::pair<double, double> sandwich_sd(const std::vector<const ceres::CostFunction*>& fns, double s, double tau,
                                      double huber_a_per_res) {
  double a00 = 0, a01 = 0, a11 = 0, b00 = 0, b01 = 0, b11 = 0;
  const double p[2] = {s, tau};
  const double* pp[2] = {&p[0], &p[1]};
  std::vector<double> r, j0, j1;
  for (const auto* cf : fns) {
    const std::size_t n = std::size_t(cf->num_residuals());
    r.assign(n, 0);
    j0.assign(n, 0);
    j1.assign(n, 0);
    double* jac[2] = {j0.data(), j1.data()};
    if (!cf->Evaluate(pp, r.data(), jac)) return {NAN, NAN};
    double rr = 0, g0 = 0, g1 = 0, q00 = 0, q01 = 0, q11 = 0;
    for (std::size_t k = 0; k < n; ++k) {
      rr += r[k] * r[k];
      g0 += j0[k] * r[k];
      g1 += j1[k] * r[k];
      q00 += j0[k] * j0[k];
      q01 += j0[k] * j1[k];
      q11 += j1[k] * j1[k];
    }
    const double a = huber_a_per_res * std::sqrt(double(n));
    const double w = huber_a_per_res > 0 && rr > a * a ? a / std::sqrt(rr) : 1.0;
    a00 += w * q00;
    a01 += w * q01;
    a11 += w * q11;
    b00 += w * w * g0 * g0;
    b01 += w * w * g0 * g1;
    b11 += w * w * g1 * g1;
  }
  const double C = double(fns.size()), det = a00 * a11 - a01 * a01;
  if (C < 2 || !(det > 0)) return {NAN, NAN};
  // A^-1 = [a11 -a01; -a01 a00] / det; V = A^-1 B A^-1.
  const double i00 = a11 / det, i01 = -a01 / det, i11 = a00 / det;
  const double m00 = i00 * b00 + i01 * b01, m01 = i00 * b01 + i01 * b11;  // row 0 of A^-1 B
  const double m10 = i01 * b00 + i11 * b01, m11 = i01 * b01 + i11 * b11;  // row 1
  const double v00 = m00 * i00 + m01 * i01, v11 = m10 * i01 + m11 * i11;
  const double f = C / (C - 1);
  return {std::sqrt(v00 * f), std::sqrt(v11 * f)};
}

SpeedResponseSolve solve_speed_response(ceres::Problem& problem, double& s, double& tau) {
  problem.SetParameterLowerBound(&s, 0, 1e-5);
  problem.SetParameterUpperBound(&s, 0, 1.0);
  problem.SetParameterLowerBound(&tau, 0, 0.01);
  problem.SetParameterUpperBound(&tau, 0, 30.0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.num_threads = 1;  // bit-identical results: Ceres sums the blocks in order
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  return {sum.final_cost, sum.num_residuals};
}

InnovationFit fit_innovations(const std::vector<FilterSegment>& segs, double s0, double tau0, double dt_s,
                              const NoiseModel& noise, double huber_k) {
  InnovationFit f;
  f.s = s0;
  f.tau = tau0;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<const ceres::CostFunction*> fns;
  for (const auto& sg : segs) {
    const int nres = 2 * innovations_of(sg);
    if (nres == 0) continue;
    auto* cf = new ceres::AutoDiffCostFunction<InnovationCost, ceres::DYNAMIC, 1, 1>(
        new InnovationCost{&sg, segment_gains(sg, s0, tau0, dt_s, noise), dt_s}, nres);
    ceres::LossFunction* loss = huber_k > 0 ? new ceres::HuberLoss(huber_k * std::sqrt(double(nres))) : nullptr;
    problem.AddResidualBlock(cf, loss, &f.s, &f.tau);
    fns.push_back(cf);
  }
  if (fns.empty()) return f;
  const SpeedResponseSolve sum = solve_speed_response(problem, f.s, f.tau);
  ceres::CRSMatrix J;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &J);
  for (int i = 0; i < J.num_rows; ++i)
    for (int k = J.rows[i]; k < J.rows[i + 1]; ++k) (J.cols[k] == 0 ? f.jtj_s : f.jtj_tau) += J.values[k] * J.values[k];
  const double N = double(sum.num_residuals);
  f.rms_whitened = std::sqrt(2 * sum.final_cost / std::max(1.0, N));
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{&f.s, &f.s}, {&f.tau, &f.tau}};
  if (cov.Compute(blocks, &problem)) {
    double vs, vt;
    cov.GetCovarianceBlock(&f.s, &f.s, &vs);
    cov.GetCovarianceBlock(&f.tau, &f.tau, &vt);
    const double scale = N > 2 ? 2.0 * sum.final_cost / (N - 2) : NAN;
    f.cov_sd_s = std::sqrt(vs * scale);
    f.cov_sd_tau = std::sqrt(vt * scale);
    f.cov_ok = std::isfinite(f.cov_sd_s) && std::isfinite(f.cov_sd_tau);
  }
  f.sd_s = f.cov_sd_s;
  f.sd_tau = f.cov_sd_tau;
  if (f.cov_ok) {
    const auto [sw_s, sw_tau] = sandwich_sd(fns, f.s, f.tau, huber_k);
    f.sandwich_sd_s = sw_s;
    f.sandwich_sd_tau = sw_tau;
    if (std::isfinite(sw_s) && std::isfinite(sw_tau)) {
      f.sd_s = std::max(f.sd_s, sw_s);
      f.sd_tau = std::max(f.sd_tau, sw_tau);
    }
  }
  return f;
}

}  // namespace gs::fit::detail
