// SPDX-License-Identifier: MIT
#include "fit/friction_bracket.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace gs::fit {

FrictionStart bracket_friction(const BatchCost& costs) {
  constexpr int kLast = 7;
  auto lattice = [](int k) { return 0.02 * std::ldexp(1.0, k); };
  std::map<int, double> c;  // lattice index -> cost
  int evaluated = 0;
  auto scan = [&](std::vector<int> ks) {
    std::erase_if(ks, [&](int k) { return k < 0 || k > kLast || c.count(k); });
    if (ks.empty()) return;
    std::vector<double> mus;
    for (int k : ks) mus.push_back(lattice(k));
    const std::vector<double> f = costs(mus);
    for (std::size_t i = 0; i < ks.size(); ++i) c[ks[i]] = f.at(i);
    evaluated += int(ks.size());
  };
  auto argmin = [&] {
    return std::min_element(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.second < b.second; })
        ->first;
  };
  scan({2, 4, 6});
  int kb = argmin();
  for (; (kb > 0 && !c.count(kb - 1)) || (kb < kLast && !c.count(kb + 1)); kb = argmin()) scan({kb - 1, kb + 1});
  FrictionStart best{lattice(kb), c[kb], evaluated};
  if (kb == 0 || kb == kLast) return best;
  const double x0 = lattice(kb - 1), x1 = lattice(kb), x2 = lattice(kb + 1);
  const double f0 = c[kb - 1], f1 = c[kb], f2 = c[kb + 1];
  const double num = (x1 - x0) * (x1 - x0) * (f1 - f2) - (x1 - x2) * (x1 - x2) * (f1 - f0);
  const double den = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0);
  if (!(den < 0 || den > 0)) return best;  // three equal costs: no vertex
  const double v = std::clamp(x1 - 0.5 * num / den, x0, x2);
  if (v == x0 || v == x1 || v == x2) return best;
  const double fv = costs({v}).at(0);
  ++best.evaluated;
  if (fv < best.cost) best = {v, fv, best.evaluated};
  return best;
}

}  // namespace gs::fit
