// SPDX-License-Identifier: MIT
// Recording folders (core/recording.h: robots.csv, lights.csv, object.csv, rig.toml) through
// read_recording(), the reader the fit and `validate` use.
// Input: sections, each starting with a line "--- NAME" (NAME one of the four files); a file
// without a section is absent from the folder. Bytes before the first section are ignored.
// Properties of an accepted recording: times never decrease, masks are 0..255, no NaN position.
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/recording.h"
#include "tests/fuzz/fuzz_target.h"

namespace gs::fuzz {

int recording_csv(const std::uint8_t* data, std::size_t size) {
  static const char* const kFiles[] = {"robots.csv", "lights.csv", "object.csv", "rig.toml"};
  const std::string_view in = as_text(data, size);
  Scratch& scratch = Scratch::get();
  for (const char* f : kFiles) scratch.remove(f);
  // Split at lines "--- NAME".
  std::size_t pos = 0;
  std::string current;
  std::string body;
  auto flush = [&] {
    if (!current.empty()) scratch.write(current, body);
    body.clear();
  };
  while (pos <= in.size()) {
    std::size_t end = in.find('\n', pos);
    const bool last = end == std::string_view::npos;
    if (last) end = in.size();
    const std::string_view line = in.substr(pos, end - pos);
    std::string name;
    if (line.substr(0, 4) == "--- ") {
      for (const char* f : kFiles)
        if (line.substr(4) == f) name = f;
    }
    if (!name.empty()) {
      flush();
      current = name;
    } else if (!current.empty()) {
      body.append(line);
      if (!last) body.push_back('\n');
    }
    if (last) break;
    pos = end + 1;
  }
  flush();

  Recording rec;
  try {
    rec = read_recording(scratch.dir());
  } catch (const gs::Error&) {
    return 0;
  }
  for (std::size_t i = 0; i < rec.robots.size(); ++i) {
    const auto& d = rec.robots[i];
    GS_FUZZ_CHECK(std::isfinite(d.t_s) && std::isfinite(d.x_m) && std::isfinite(d.y_m), "finite detections");
    if (i > 0) GS_FUZZ_CHECK(d.t_s >= rec.robots[i - 1].t_s, "robot times never decrease");
  }
  for (std::size_t i = 0; i < rec.lights.size(); ++i) {
    GS_FUZZ_CHECK(rec.lights[i].mask <= 255, "masks are 0..255");
    GS_FUZZ_CHECK(std::isfinite(rec.lights[i].t_s), "finite light times");
    if (i > 0) GS_FUZZ_CHECK(rec.lights[i].t_s >= rec.lights[i - 1].t_s, "light times never decrease");
  }
  return 0;
}

}  // namespace gs::fuzz
