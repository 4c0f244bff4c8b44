// SPDX-License-Identifier: MIT
#include "core/engine_info.h"

#include <box2d/box2d.h>
#include <fmt/format.h>

namespace gs {

std::string physics_engine_version() {
  return fmt::format("{}.{}.{}", b2_version.major, b2_version.minor, b2_version.revision);
}

}  // namespace gs
