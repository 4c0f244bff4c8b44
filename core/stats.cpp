// SPDX-License-Identifier: MIT
#include "core/stats.h"

namespace gs {

SwarmStats swarm_stats(std::span<const Vec2> p, std::span<const Vec2> v) {
  SwarmStats s;
  const double n = static_cast<double>(p.size());
  if (p.empty()) return s;
  for (auto q : p) s.mean_m = s.mean_m + q;
  s.mean_m = (1.0 / n) * s.mean_m;
  for (auto q : p) {
    Vec2 d = q - s.mean_m;
    s.var_x_m2 += d.x * d.x;
    s.var_y_m2 += d.y * d.y;
    s.cov_xy_m2 += d.x * d.y;
  }
  s.var_x_m2 /= n;
  s.var_y_m2 /= n;
  s.cov_xy_m2 /= n;
  for (auto q : v) s.mean_velocity_mps = s.mean_velocity_mps + q;
  if (!v.empty()) s.mean_velocity_mps = (1.0 / static_cast<double>(v.size())) * s.mean_velocity_mps;
  return s;
}

std::vector<std::uint8_t> contact_set(int n, const std::vector<std::pair<int, int>>& pairs,
                                      const std::vector<int>& on_object) {
  // Adjacency in compressed rows: degree count, prefix sums, fill.
  std::vector<int> start(std::size_t(n) + 1, 0), adj(pairs.size() * 2);
  for (auto [i, j] : pairs) {
    ++start[std::size_t(i) + 1];
    ++start[std::size_t(j) + 1];
  }
  for (int i = 0; i < n; ++i) start[std::size_t(i) + 1] += start[std::size_t(i)];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (auto [i, j] : pairs) {
    adj[std::size_t(fill[std::size_t(i)]++)] = j;
    adj[std::size_t(fill[std::size_t(j)]++)] = i;
  }
  std::vector<std::uint8_t> rho(std::size_t(n), 0);
  std::vector<int> queue;
  queue.reserve(std::size_t(n));
  for (int i : on_object)
    if (!rho[std::size_t(i)]) {
      rho[std::size_t(i)] = 1;
      queue.push_back(i);
    }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    int i = queue[q];
    for (int k = start[std::size_t(i)]; k < start[std::size_t(i) + 1]; ++k) {
      int j = adj[std::size_t(k)];
      if (!rho[std::size_t(j)]) {
        rho[std::size_t(j)] = 1;
        queue.push_back(j);
      }
    }
  }
  return rho;
}

double input_torque(std::span<const Vec2> p, std::span<const std::uint8_t> rho, Vec2 u, Vec2 about) {
  double tau = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (rho[i]) tau += cross(p[i] - about, u);
  return tau;
}

Vec2 input_force(std::span<const std::uint8_t> rho, Vec2 u) {
  double k = 0.0;
  for (auto r : rho) k += r;
  return k * u;
}

}  // namespace gs
