// SPDX-License-Identifier: MIT
#include "fit/fitted_value.h"

#include <fmt/format.h>

namespace gs::fit::detail {

void set_status(CalibratedValue& v, double value, double sd, bool cov_ok, double jtj, double jtj_max, double lo,
                double hi, double max_rel_sd, const char* name, std::vector<std::string>& msgs) {
  std::string why;
  if (jtj <= 1e-12 * jtj_max || jtj == 0) why = "the residuals do not depend on it (rank-deficient covariance)";
  else if (!cov_ok) why = "rank-deficient covariance";
  else if (value <= lo * 1.0001 || value >= hi * 0.9999) why = fmt::format("the fit ran to its bound ({})", value);
  else if (sd > max_rel_sd * value)
    why = fmt::format("sd {:.3g} is more than {:.0f} % of the value {:.3g}", sd, 100 * max_rel_sd, value);
  if (why.empty()) {
    v.value = value;
    v.sd = sd;
    v.status = "fitted";
  } else {
    v.value.reset();
    v.sd.reset();
    v.status = "not identifiable: " + why;
    msgs.push_back(fmt::format("{} not identifiable: {}", name, why));
  }
}

}  // namespace gs::fit::detail
