// SPDX-License-Identifier: MIT
#include "fit/replay_cache.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/parallel_for.h"

namespace gs::fit::detail {

void ReplayCache::prepare(const std::vector<double>& mus) {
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

const ReplayResult& ReplayCache::at(std::size_t w, double mu) {
  prepare({mu});
  return cache_.at(mu)[w];
}

double ReplayCache::cost(double mu) {
  prepare({mu});
  double c = 0;
  for (const auto& rr : cache_.at(mu))
    for (double v : rr.r) c += v * v;
  return c;
}

double ReplayCache::window_cost(std::size_t w, double mu) {
  double c = 0;
  for (double v : at(w, mu).r) c += v * v;
  return c;
}

double ReplayCache::step(double mu) const {
  return std::max(std::sqrt(std::numeric_limits<double>::epsilon()), std::abs(mu) * step_rel_);
}

}  // namespace gs::fit::detail
