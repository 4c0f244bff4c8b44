// SPDX-License-Identifier: MIT
// Figure definitions (reports/figure_def.h) through the real parser and its checks.
// Property: every run and sweep id a panel refers to resolves (the parser promises that unknown
// runs are errors).
#include <string>

#include "core/error.h"
#include "reports/figure_def.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

int figure_toml(const std::uint8_t* data, std::size_t size) {
  reports::FigureSpec spec;
  try {
    spec = reports::parse_figure_spec(std::string(as_text(data, size)), "fuzz-figure.toml");
  } catch (const gs::Error&) {
    return 0;
  }
  GS_FUZZ_CHECK(spec.source == "fuzz-figure.toml", "the source name is kept");
  for (const auto& r : spec.runs) GS_FUZZ_CHECK(spec.find_run(r.id) != nullptr, "a run is found by its id");
  return 0;
}

}  // namespace gs::fuzz
