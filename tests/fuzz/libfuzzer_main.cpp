// SPDX-License-Identifier: MIT
// libFuzzer's entry for one target: compiled once per target with -DGS_FUZZ_ENTRY=<name>.
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gs::fuzz::GS_FUZZ_ENTRY(data, size);
}
