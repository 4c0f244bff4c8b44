// SPDX-License-Identifier: MIT
// tests/golden/manifest.toml: read with toml++, written by hand so that the layout (header comment,
// one table per image in key order, fixed field order) is stable and diffs stay readable.
#include <fmt/core.h>

#include <filesystem>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image/golden.h"

namespace gs::render {
namespace {

std::string toml_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string toml_float(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }

template <class T>
T field(const std::string& path, const toml::table& t, const char* key, const std::string& where) {
  const toml::node* n = t.get(key);
  if (!n) input_error(path, line_of(t), where + "." + key, "missing");
  auto v = n->value<T>();
  if (!v) input_error(path, line_of(*n), where + "." + key, "has the wrong type");
  return *v;
}

}  // namespace

std::string golden_key(const std::string& suite, const std::string& name) {
  return suite.empty() ? name : suite + "/" + name;
}

std::map<std::string, GoldenEntry> read_golden_manifest(const std::string& path) {
  std::map<std::string, GoldenEntry> out;
  if (!std::filesystem::exists(path)) return out;
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    input_error(path, static_cast<long>(e.source().begin.line), "", std::string(e.description()));
  }
  const toml::node* images = doc.get("images");
  if (!images) return out;
  if (!images->is_table()) input_error(path, line_of(*images), "images", "must be a table");
  for (const auto& [key, node] : *images->as_table()) {
    const std::string where = "images." + std::string(key.str());
    if (!node.is_table()) input_error(path, line_of(node), where, "must be a table");
    const toml::table& t = *node.as_table();
    GoldenEntry e;
    e.suite = field<std::string>(path, t, "suite", where);
    e.name = field<std::string>(path, t, "name", where);
    e.command = field<std::string>(path, t, "command", where);
    e.renderer = field<std::string>(path, t, "renderer", where);
    e.sha256 = field<std::string>(path, t, "sha256", where);
    e.width = static_cast<int>(field<std::int64_t>(path, t, "width", where));
    e.height = static_cast<int>(field<std::int64_t>(path, t, "height", where));
    e.tolerance.max_delta = static_cast<int>(field<std::int64_t>(path, t, "max_delta", where));
    e.tolerance.max_fraction = field<double>(path, t, "max_fraction", where);
    if (golden_key(e.suite, e.name) != key.str())
      input_error(path, line_of(t), where, "key does not match suite/name '" + golden_key(e.suite, e.name) + "'");
    out[std::string(key.str())] = e;
  }
  return out;
}

void write_golden_manifest(const std::string& path, const std::map<std::string, GoldenEntry>& entries) {
  std::string s =
      "# Golden-image manifest (see render/image/golden.h). One table per baseline\n"
      "# tests/golden/<suite>/<name>.png. sha256 is the SHA-256 of the decoded RGB pixels\n"
      "# (render::pixel_sha256), not of the PNG bytes. Rewritten by\n"
      "#   GLOBALSWARM_UPDATE_GOLDEN=1 ctest -L golden\n"
      "# which keeps other entries; hand edits of max_delta / max_fraction are kept, comments are not.\n";
  for (const auto& [key, e] : entries) {
    s += fmt::format("\n[images.{}]\n", toml_quote(key));
    s += fmt::format("suite = {}\nname = {}\ncommand = {}\n", toml_quote(e.suite), toml_quote(e.name),
                     toml_quote(e.command));
    s += fmt::format("width = {}\nheight = {}\nsha256 = {}\n", e.width, e.height, toml_quote(e.sha256));
    s += fmt::format("max_delta = {}\nmax_fraction = {}\nrenderer = {}\n", e.tolerance.max_delta,
                     toml_float(e.tolerance.max_fraction), toml_quote(e.renderer));
  }
  write_file_atomic(path, s);
}

}  // namespace gs::render
