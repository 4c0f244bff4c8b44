// SPDX-License-Identifier: MIT
// Checked reading of the reports module's TOML files (figure definitions, the reference values,
// the discrepancies table).
//
// Why it exists: every file the reports read is checked the same way, and every bad value is an
// error "SOURCE:LINE: field 'KEY': message" (gs::input_error) naming the file, the line and the
// dotted key: unknown keys, missing required ones, wrong types and values out of range. The
// loaders call these accessors instead of toml++'s value_or(), which would drop a misspelt key
// in silence. `prefix` is the dotted path of the table read ("panel[1].", "claim.door."), so
// that a message names the full key.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/error.h"

namespace gs::reports {

class TomlReader {
 public:
  explicit TomlReader(std::string source) : src_(std::move(source)) {}

  /// Throws gs::Error "SOURCE:LINE: field 'KEY': MSG", the line of n (0 when n is null).
  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& msg) const;

  /// Fails on the first key of t that is not in keys.
  void known(const toml::table& t, std::initializer_list<const char*> keys, const std::string& prefix) const;

  /// A string; absent: def, or an error when required.
  std::string str(const toml::table& t, const char* key, const std::string& prefix, std::string def = {},
                  bool required = false) const;
  /// A required, non-empty string.
  std::string text(const toml::table& t, const char* key, const std::string& prefix) const;

  /// A finite number (integer or float); absent: def.
  double num(const toml::table& t, const char* key, const std::string& prefix, double def) const;
  /// A required finite number in [lo, hi].
  double num_in(const toml::table& t, const char* key, const std::string& prefix, double lo, double hi) const;
  std::optional<double> opt_num(const toml::table& t, const char* key, const std::string& prefix) const;
  /// A required integer in [lo, hi] (TOML integer, not 3.0).
  long long integer_in(const toml::table& t, const char* key, const std::string& prefix, long long lo,
                       long long hi) const;

  bool boolean(const toml::table& t, const char* key, const std::string& prefix, bool def) const;

  /// Parses a string value with one of the gs::plot parse_* functions; its gs::Error gets the
  /// location. Absent: nullopt.
  template <class F>
  auto parsed(const toml::table& t, const char* key, const std::string& prefix, F parse) const
      -> std::optional<decltype(parse(std::string_view{}))> {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(n, prefix + key, "must be a string");
    try {
      return parse(n->as_string()->get());
    } catch (const Error& e) {
      fail(n, prefix + key, e.what());
    }
  }

  /// The elements of an array of tables ([[key]] or key = [{...}, ...]); absent: empty.
  std::vector<const toml::table*> tables(const toml::table& t, const char* key, const std::string& prefix) const;
  /// A required table ([key] or key = {...}).
  const toml::table& table(const toml::table& t, const char* key, const std::string& prefix) const;

  long line(const toml::table& t) const { return static_cast<long>(t.source().begin.line); }
  const std::string& source() const { return src_; }

 private:
  std::string src_;
};

}  // namespace gs::reports
