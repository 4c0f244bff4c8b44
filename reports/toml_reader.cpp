// SPDX-License-Identifier: MIT
#include "reports/toml_reader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace gs::reports {

void TomlReader::fail(const toml::node* n, const std::string& key, const std::string& msg) const {
  input_error(src_, n ? static_cast<long>(n->source().begin.line) : 0, key, msg);
}

void TomlReader::known(const toml::table& t, std::initializer_list<const char*> keys, const std::string& prefix) const {
  for (const auto& [k, v] : t) {
    std::string_view name = k.str();
    if (std::none_of(keys.begin(), keys.end(), [&](const char* x) { return name == x; }))
      fail(&v, prefix + std::string(name), "unknown key");
  }
}

std::string TomlReader::str(const toml::table& t, const char* key, const std::string& prefix, std::string def,
                            bool required) const {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(&t, prefix + key, "is required");
    return def;
  }
  if (!n->is_string()) fail(n, prefix + key, "must be a string");
  return std::string(n->as_string()->get());
}

std::string TomlReader::text(const toml::table& t, const char* key, const std::string& prefix) const {
  std::string s = str(t, key, prefix, {}, true);
  if (s.empty()) fail(t.get(key), prefix + key, "must not be empty");
  return s;
}

double TomlReader::num(const toml::table& t, const char* key, const std::string& prefix, double def) const {
  const toml::node* n = t.get(key);
  if (!n) return def;
  if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
  if (n->is_floating_point()) {
    double v = n->as_floating_point()->get();
    if (!std::isfinite(v)) fail(n, prefix + key, "must be a finite number");
    return v;
  }
  fail(n, prefix + key, "must be a number");
}

double TomlReader::num_in(const toml::table& t, const char* key, const std::string& prefix, double lo,
                          double hi) const {
  if (!t.get(key)) fail(&t, prefix + key, "is required");
  const double v = num(t, key, prefix, 0);
  if (v < lo || v > hi) fail(t.get(key), prefix + key, fmt::format("{} is not in [{}, {}]", v, lo, hi));
  return v;
}

std::optional<double> TomlReader::opt_num(const toml::table& t, const char* key, const std::string& prefix) const {
  if (!t.get(key)) return std::nullopt;
  return num(t, key, prefix, 0);
}

long long TomlReader::integer_in(const toml::table& t, const char* key, const std::string& prefix, long long lo,
                                 long long hi) const {
  const toml::node* n = t.get(key);
  if (!n) fail(&t, prefix + key, "is required");
  if (!n->is_integer()) fail(n, prefix + key, "must be an integer");
  const long long v = n->as_integer()->get();
  if (v < lo || v > hi) fail(n, prefix + key, fmt::format("{} is not in [{}, {}]", v, lo, hi));
  return v;
}

bool TomlReader::boolean(const toml::table& t, const char* key, const std::string& prefix, bool def) const {
  const toml::node* n = t.get(key);
  if (!n) return def;
  if (!n->is_boolean()) fail(n, prefix + key, "must be true or false");
  return n->as_boolean()->get();
}

std::vector<const toml::table*> TomlReader::tables(const toml::table& t, const char* key,
                                                   const std::string& prefix) const {
  std::vector<const toml::table*> out;
  const toml::node* n = t.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(n, prefix + key, fmt::format("must be an array of tables ([[{}{}]])", prefix, key));
  for (const toml::node& e : *a) {
    if (!e.is_table()) fail(&e, prefix + key, "must be an array of tables");
    out.push_back(e.as_table());
  }
  return out;
}

const toml::table& TomlReader::table(const toml::table& t, const char* key, const std::string& prefix) const {
  const toml::node* n = t.get(key);
  if (!n) fail(&t, prefix + key, fmt::format("a [{}{}] table is required", prefix, key));
  if (!n->is_table()) fail(n, prefix + key, fmt::format("must be a table ([{}{}])", prefix, key));
  return *n->as_table();
}

}  // namespace gs::reports
