// SPDX-License-Identifier: MIT
// Internal to fit/: stage 1 on free stretches by their one-step prediction errors (innovations).
//
// Why: in a closed loop the lights depend on the robots' own noisy motion (the controller reacts
// to the measured swarm), so a light change's time is correlated with the heading noise that came
// before it. A segment's position residuals are a random walk: the residual at a sample holds all
// the noise since the segment's start, so it is correlated with the light history the model is
// integrated through, and least squares on positions is biased (by about +1 to +3 % in the
// response time on the virtual rig's closed loops) with sds too small for the scatter over seeds.
// The innovation of a sample (its recorded position minus the position predicted from the samples
// before it, by a Kalman filter of position and velocity) holds only the noise since the previous
// sample: the lights in force until then were chosen from earlier frames, so the innovations are
// uncorrelated with the regressors, and with the right noise model they are white, which makes
// the Ceres covariance honest (the prediction-error method, the direct approach to closed-loop
// identification).
//
// The filter is the simulator's discrete dynamics (core/kilobot.h): per step of dt,
// v' = a v + (1 - a) s (h + e h_perp), x' = x + dt v', a = exp(-dt / tau), e the heading error
// (Gaussian, sd heading_sd_rad, per robot per step), and detections x + n, n Gaussian with sd
// tracking_sd_m per axis. Each segment starts from its first detection and a velocity of zero with
// a sd of the speed per axis (unknown: the robot may just have left a wall). The two noise sds are
// estimated first by maximum likelihood at a first (s, tau); then the filter's gains are held fixed
// (computed at that first estimate) and Ceres fits (s, tau) to the whitened innovations.
#pragma once

#include <vector>

#include "core/geometry.h"

namespace ceres {
class CostFunction;
class Problem;
}  // namespace ceres

namespace gs::fit::detail {

/// One free-motion segment for the filter: the knots after its first sample (interval length L,
/// the heading h toward the lit lights in it, the sample that ends it or -1 for a light change)
/// and the detections relative to any fixed origin, m.
struct FilterSegment {
  std::vector<double> L;
  std::vector<Vec2> h;
  std::vector<int> sample;
  std::vector<double> ox, oy;
};

/// The noise the filter assumes.
struct NoiseModel {
  double heading_sd_rad = 0.1;  ///< per robot per simulator step
  double tracking_sd_m = 1e-3;  ///< per axis
};

/// Log-likelihood of the segments' innovations at (s, tau) and `noise` (Gaussian; for the noise
/// estimate), with the simulator step dt_s.
double innovation_loglik(const std::vector<FilterSegment>& segs, double s, double tau, double dt_s,
                         const NoiseModel& noise);

/// Maximum-likelihood noise sds at (s, tau): coordinate-wise golden-section searches in log scale,
/// heading sd in [1e-4, 1] rad, tracking sd in [1e-6, 0.02] m, on at most max_samples detections.
NoiseModel estimate_noise(const std::vector<FilterSegment>& segs, double s, double tau, double dt_s,
                          long max_samples = 40000);

struct InnovationFit {
  double s = 0, tau = 0;
  double sd_s = 0, sd_tau = 0;  ///< the larger of the scaled covariance and the segment sandwich
  double cov_sd_s = 0, cov_sd_tau = 0, sandwich_sd_s = 0, sandwich_sd_tau = 0;
  bool cov_ok = false;
  double jtj_s = 0, jtj_tau = 0;  ///< the diagonal of J^T J (0: no effect on the innovations)
  double rms_whitened = 0;        ///< RMS of the whitened innovations (about 1 with the right noise)
};

/// Fits (s, tau) to the whitened innovations, gains held at (s0, tau0, noise); Huber loss per segment
/// at huber_k whitened sds. Bounds as stage 1's.
InnovationFit fit_innovations(const std::vector<FilterSegment>& segs, double s0, double tau0, double dt_s,
                              const NoiseModel& noise, double huber_k);

/// Cluster-robust (sandwich) sds of the two parameters of the cost functions `fns` (one per
/// cluster) at (s, tau): A^-1 B A^-1 C / (C - 1), A = sum_c w_c J_c^T J_c, B = sum_c w_c^2 g_c g_c^T,
/// g_c = J_c^T r_c, w_c the Huber weight of the cluster (none when huber_a_per_res = 0).
std::pair<double, double> sandwich_sd(const std::vector<const ceres::CostFunction*>& fns, double s, double tau,
                                      double huber_a_per_res);

/// Stage 1's solve of speed s (bounded to [1e-5, 1] m/s) and response time tau ([0.01, 30] s),
/// shared by both of its residuals (light-change segments and innovations): dense QR, one thread
/// so that the blocks are summed in order and the result is bit-identical.
struct SpeedResponseSolve {
  double final_cost = 0.0;  ///< Ceres' cost, half the sum of squared residuals
  int num_residuals = 0;
};
SpeedResponseSolve solve_speed_response(ceres::Problem& problem, double& s, double& tau);

}  // namespace gs::fit::detail
