// SPDX-License-Identifier: MIT
#include "reports/plot/ticks.h"

#include <fmt/core.h>

#include <cmath>

#include "core/error.h"

namespace gs::plot {

namespace {
// step = mantissa × 10^exponent with mantissa in {1, 2, 5}.
struct Step {
  int mantissa;
  int exponent;
  double value() const {
    return exponent >= 0 ? mantissa * std::pow(10.0, exponent) : mantissa / std::pow(10.0, -exponent);
  }
  // k × step computed so that 0.1-type steps do not accumulate error (3 × 0.1 = 0.3, not
  // 0.30000000000000004).
  double multiple(long long k) const {
    return exponent >= 0 ? static_cast<double>(k * mantissa) * std::pow(10.0, exponent)
                         : static_cast<double>(k * mantissa) / std::pow(10.0, -exponent);
  }
};

Step nice(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) throw Error(fmt::format("plot ticks: invalid step {}", raw));
  int e = static_cast<int>(std::floor(std::log10(raw)));
  for (int attempt = 0; attempt < 3; ++attempt) {
    for (int m : {1, 2, 5}) {
      Step s{m, e};
      if (s.value() >= raw * (1 - 1e-12)) return s;
    }
    ++e;  // raw just below the next power of ten (log10 rounding)
  }
  return Step{1, e};
}

void check_range(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw Error(fmt::format("plot ticks: range [{}, {}] is not finite", lo, hi));
  if (!(lo < hi)) throw Error(fmt::format("plot ticks: range [{}, {}] is empty or inverted", lo, hi));
}
}  // namespace

double nice_step(double raw) { return nice(raw).value(); }

Ticks nice_ticks(double lo, double hi, int max_ticks) {
  check_range(lo, hi);
  if (max_ticks < 2) max_ticks = 2;
  Step s = nice((hi - lo) / (max_ticks - 1));
  Ticks t;
  t.step = s.value();
  t.decimals = s.exponent < 0 ? -s.exponent : 0;
  const double fuzz = 1e-9;
  long long k0 = static_cast<long long>(std::ceil(lo / t.step - fuzz));
  long long k1 = static_cast<long long>(std::floor(hi / t.step + fuzz));
  for (long long k = k0; k <= k1; ++k) {
    double v = s.multiple(k);
    t.values.push_back(v == 0 ? 0.0 : v);  // no -0
  }
  return t;
}

Limits auto_limits(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
    throw Error(fmt::format("plot limits: data range [{}, {}] is invalid", lo, hi));
  if (lo == hi) {
    double pad = lo == 0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  if (max_ticks < 2) max_ticks = 2;
  Step s = nice((hi - lo) / (max_ticks - 1));
  double step = s.value();
  // Data within 0.1 % of a step beyond a tick end on that tick (-2.5e-6 gives 0, not -10).
  const double fuzz = 1e-3;
  Limits l;
  l.lo = s.multiple(static_cast<long long>(std::floor(lo / step + fuzz)));
  l.hi = s.multiple(static_cast<long long>(std::ceil(hi / step - fuzz)));
  if (l.lo == 0) l.lo = 0.0;
  if (l.hi == 0) l.hi = 0.0;
  return l;
}

std::string tick_label(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", std::fabs(value), decimals < 0 ? 0 : decimals);
  bool zero = s.find_first_not_of("0.") == std::string::npos;
  if (value < 0 && !zero) s = "\u2212" + s;
  return s;
}

}  // namespace gs::plot
