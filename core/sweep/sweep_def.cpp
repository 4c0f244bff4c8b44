// SPDX-License-Identifier: MIT
#include "core/sweep/sweep_def.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <set>

#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_limits.h"
#include "core/toml_parse.h"
#include "core/toml_text.h"

namespace gs::sweep {

std::string Value::csv() const {
  switch (kind) {
    case Kind::integer:
      return std::to_string(i);
    case Kind::real:
      return fmt::format("{}", x);
    case Kind::boolean:
      return b ? "true" : "false";
    case Kind::text:
      return s;
  }
  return {};
}

std::string Value::toml() const {
  switch (kind) {
    case Kind::integer:
      return std::to_string(i);
    case Kind::real:
      return toml_double(x);
    case Kind::boolean:
      return b ? "true" : "false";
    case Kind::text:
      return toml_string(s);
  }
  return {};
}

std::optional<double> Value::number() const {
  switch (kind) {
    case Kind::integer:
      return double(i);
    case Kind::real:
      return x;
    case Kind::boolean:
      return b ? 1.0 : 0.0;
    case Kind::text:
      return std::nullopt;
  }
  return std::nullopt;
}

std::size_t SweepDef::points() const {
  if (parameters.empty()) return 1;
  if (combine == Combine::zip) return parameters.front().values.size();
  std::size_t n = 1;
  for (const auto& p : parameters)
    if (!p.with_previous) n *= p.values.size();
  return n;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t derived_seed(std::uint64_t sweep_seed, std::uint64_t run_index) {
  return splitmix64(splitmix64(sweep_seed) + run_index) >> 11;
}

std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

namespace {

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }

struct Ctx {
  const std::string& src;
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& msg) const {
    input_error(src, line_of(n), key, msg);
  }
  [[noreturn]] void fail(long line, const std::string& key, const std::string& msg) const {
    input_error(src, line, key, msg);
  }
  void only_keys(const toml::table& t, const std::string& prefix, std::initializer_list<const char*> allowed) const {
    for (const auto& [k, v] : t) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || k.str() == a;
      if (!ok) {
        std::string names;
        for (const char* a : allowed) names += std::string(names.empty() ? "" : ", ") + a;
        fail(v, prefix + std::string(k.str()), fmt::format("unknown key (expected one of: {})", names));
      }
    }
  }
  std::string str(const toml::node& n, const std::string& key) const {
    if (auto s = n.value<std::string>(); s && n.is_string()) return *s;
    fail(n, key, "expected a string");
  }
  long long integer(const toml::node& n, const std::string& key) const {
    if (!n.is_integer()) fail(n, key, "expected an integer");
    return *n.value<long long>();
  }
  double real(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(n, key, "expected a number");
    double x = *n.value<double>();
    if (!std::isfinite(x)) fail(n, key, "must be finite");
    return x;
  }
  bool boolean(const toml::node& n, const std::string& key) const {
    if (!n.is_boolean()) fail(n, key, "expected true or false");
    return *n.value<bool>();
  }
  const toml::array& array(const toml::node& n, const std::string& key) const {
    if (!n.is_array()) fail(n, key, "expected an array");
    return *n.as_array();
  }
  const toml::table& table(const toml::node& n, const std::string& key) const {
    if (!n.is_table()) fail(n, key, "expected a table");
    return *n.as_table();
  }
};

Value value_of(const Ctx& c, const toml::node& n, const std::string& key) {
  Value v;
  if (n.is_integer()) {
    v.kind = Value::Kind::integer;
    v.i = *n.value<long long>();
  } else if (n.is_floating_point()) {
    v.kind = Value::Kind::real;
    v.x = c.real(n, key);
  } else if (n.is_boolean()) {
    v.kind = Value::Kind::boolean;
    v.b = *n.value<bool>();
  } else if (n.is_string()) {
    v.kind = Value::Kind::text;
    v.s = *n.value<std::string>();
  } else {
    c.fail(n, key, "expected a number, a boolean or a string");
  }
  return v;
}

// A float range value, rounded to 12 significant digits so that 0.3 + 7 * 0.01 is 0.37.
double tidy(double x) {
  double y = std::stod(fmt::format("{:.12g}", x));
  return y == 0 ? 0.0 : y;
}

// A scenario key as a parameter names it.
std::string parameter_key(const Ctx& c, const toml::node& key, const std::string& field) {
  std::string k = c.str(key, field);
  if (k.empty() || k.find_first_of(" =\t") != std::string::npos || k.front() == '.' || k.back() == '.')
    c.fail(key, field, fmt::format("'{}' is not a scenario key like \"controller.torque.C\"", k));
  if (k == "run.seed") c.fail(key, field, "the seed is set by [sweep] seed/seeds/seed_list, not a parameter");
  return k;
}

// One parameter's values, each node named by field(i): one type for all ([0.5, 1] means 1.0).
template <class Field>
std::vector<Value> parameter_values(const Ctx& c, const std::vector<const toml::node*>& nodes, Field&& field) {
  std::vector<Value> out;
  bool any_real = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.push_back(value_of(c, *nodes[i], field(i)));
    any_real = any_real || out.back().kind == Value::Kind::real;
  }
  const auto kind0 = out.front().kind;
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto& v = out[i];
    if (any_real && v.kind == Value::Kind::integer) {
      v.kind = Value::Kind::real;
      v.x = double(v.i);
    }
    bool numeric0 = kind0 == Value::Kind::integer || kind0 == Value::Kind::real;
    bool numeric = v.kind == Value::Kind::integer || v.kind == Value::Kind::real;
    if (numeric != numeric0 || (!numeric && v.kind != kind0))
      c.fail(*nodes[i], field(i), "all values of a parameter must have one type");
  }
  return out;
}

// keys = ["a", "b", ...] with values = [[a0, b0, ...], [a1, b1, ...], ...]: one parameter per
// key, each after the first taken together with the one before it.
std::vector<ParameterDef> parse_group(const Ctx& c, const toml::table& t, const std::string& pre, long line) {
  if (t.get("start") || t.get("stop") || t.get("step"))
    c.fail(*t.get("keys"), pre + "keys", "keys = [...] takes values = [[...], ...], not start/stop/step");
  const auto& ka = c.array(*t.get("keys"), pre + "keys");
  if (ka.size() < 2) c.fail(*t.get("keys"), pre + "keys", "needs at least two keys (use key = \"...\" for one)");
  const toml::node* values = t.get("values");
  if (!values) c.fail(line, pre + "values", "missing: a list of tuples, one value per key, e.g. [[40, 22, 1.05]]");
  const auto& rows = c.array(*values, pre + "values");
  if (rows.empty()) c.fail(*values, pre + "values", "is empty");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string f = fmt::format("{}values[{}]", pre, i);
    const auto& row = c.array(*rows.get(i), f);
    if (row.size() != ka.size())
      c.fail(*rows.get(i), f, fmt::format("has {} values for {} keys", row.size(), ka.size()));
  }
  std::vector<ParameterDef> out;
  for (std::size_t j = 0; j < ka.size(); ++j) {
    ParameterDef p;
    p.line = line;
    p.key = parameter_key(c, *ka.get(j), fmt::format("{}keys[{}]", pre, j));
    p.with_previous = j > 0;
    std::vector<const toml::node*> col;
    for (std::size_t i = 0; i < rows.size(); ++i) col.push_back(rows.get(i)->as_array()->get(j));
    p.values = parameter_values(c, col, [&](std::size_t i) { return fmt::format("{}values[{}][{}]", pre, i, j); });
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<ParameterDef> parse_parameter(const Ctx& c, const toml::table& t, std::size_t k, long line) {
  const std::string pre = fmt::format("parameter[{}].", k);
  c.only_keys(t, pre, {"key", "keys", "values", "start", "stop", "step"});
  if (t.get("keys")) {
    if (t.get("key")) c.fail(*t.get("key"), pre + "key", "give either key or keys, not both");
    return parse_group(c, t, pre, line);
  }
  ParameterDef p;
  p.line = line;
  const toml::node* key = t.get("key");
  if (!key)
    c.fail(line, pre + "key",
           "missing: the scenario key to vary, e.g. \"controller.torque.C\" (or keys = [...] for values taken "
           "together)");
  p.key = parameter_key(c, *key, pre + "key");
  const toml::node* values = t.get("values");
  const toml::node *start = t.get("start"), *stop = t.get("stop"), *step = t.get("step");
  if (values && (start || stop || step))
    c.fail(*values, pre + "values", "give either values or start/stop/step, not both");
  if (values) {
    const auto& a = c.array(*values, pre + "values");
    if (a.empty()) c.fail(*values, pre + "values", "is empty");
    std::vector<const toml::node*> nodes;
    for (std::size_t i = 0; i < a.size(); ++i) nodes.push_back(a.get(i));
    p.values = parameter_values(c, nodes, [&](std::size_t i) { return fmt::format("{}values[{}]", pre, i); });
    return {p};
  }
  if (!start || !stop || !step)
    c.fail(line, pre + (start ? (stop ? "step" : "stop") : "start"),
           "missing: give values = [...] or all of start, stop and step");
  const double a = c.real(*start, pre + "start"), b = c.real(*stop, pre + "stop"), d = c.real(*step, pre + "step");
  if (d == 0) c.fail(*step, pre + "step", "must not be 0");
  if ((b - a) * d < 0) c.fail(*step, pre + "step", fmt::format("goes away from stop ({} -> {} by {})", a, b, d));
  const double q = (b - a) / d;
  static_assert(kMaxSweepRangeValues == 1e7, "the message below states the limit");
  if (q > kMaxSweepRangeValues)
    c.fail(*step, pre + "step", fmt::format("gives more than 1e7 values ({} -> {} by {})", a, b, d));
  // Inclusive of stop, with a relative tolerance: 0.3 to 1.0 by 0.01 gives 71 values.
  const long n = static_cast<long>(std::floor(q + 1e-9)) + 1;
  const bool ints = start->is_integer() && stop->is_integer() && step->is_integer();
  for (long k2 = 0; k2 < n; ++k2) {
    Value v;
    if (ints) {
      v.kind = Value::Kind::integer;
      v.i = *start->value<long long>() + k2 * *step->value<long long>();
    } else {
      v.kind = Value::Kind::real;
      v.x = tidy(a + double(k2) * d);
    }
    p.values.push_back(v);
  }
  return {p};
}

}  // namespace

SweepDef parse_sweep(const std::string& text, const std::string& source) {
  Ctx c{source};
  toml::table doc = parse_toml_text(text, source);  // a syntax error names the field too
  c.only_keys(doc, "", {"sweep", "parameter", "outputs", "aggregate"});
  SweepDef d;
  d.source = source;
  d.name = std::filesystem::path(source).stem().string();
  const toml::node* sw = doc.get("sweep");
  if (!sw) c.fail(1, "sweep", "missing the [sweep] table (scenario, seeds, ...)");
  const auto& st = c.table(*sw, "sweep");
  c.only_keys(st, "sweep.", {"name", "scenario", "overrides", "combine", "seed", "seeds", "seed_list"});
  if (auto* n = st.get("name")) d.name = c.str(*n, "sweep.name");
  if (d.name.empty()) d.name = "sweep";
  const toml::node* sc = st.get("scenario");
  if (!sc) c.fail(*sw, "sweep.scenario", "missing: a built-in scenario name or a TOML path");
  d.scenario = c.str(*sc, "sweep.scenario");
  d.scenario_line = line_of(*sc);
  if (d.scenario.empty()) c.fail(*sc, "sweep.scenario", "is empty");
  if (auto* n = st.get("overrides")) {
    const auto& a = c.array(*n, "sweep.overrides");
    for (std::size_t i = 0; i < a.size(); ++i) {
      std::string o = c.str(*a.get(i), fmt::format("sweep.overrides[{}]", i));
      if (o.find('=') == std::string::npos || o.front() == '=')
        c.fail(*a.get(i), fmt::format("sweep.overrides[{}]", i), fmt::format("'{}' is not KEY=VALUE", o));
      d.overrides.push_back(o);
    }
  }
  if (auto* n = st.get("combine")) {
    std::string m = c.str(*n, "sweep.combine");
    if (m == "product") d.combine = Combine::product;
    else if (m == "zip") d.combine = Combine::zip;
    else c.fail(*n, "sweep.combine", fmt::format("'{}': expected \"product\" or \"zip\"", m));
  }
  if (auto* n = st.get("seed")) {
    long long s = c.integer(*n, "sweep.seed");
    if (s < 0) c.fail(*n, "sweep.seed", "must be >= 0");
    d.seed = static_cast<std::uint64_t>(s);
  }
  const toml::node* seeds = st.get("seeds");
  const toml::node* seed_list = st.get("seed_list");
  if (seeds && seed_list) c.fail(*seed_list, "sweep.seed_list", "give either seeds (a count) or seed_list, not both");
  if (seeds) {
    long long n = c.integer(*seeds, "sweep.seeds");
    static_assert(kMaxSweepSeeds == 10'000'000, "the message below states the limit");
    if (n < 1 || n > kMaxSweepSeeds)
      c.fail(*seeds, "sweep.seeds", fmt::format("{} runs per point: expected 1..1e7", n));
    d.seeds = static_cast<int>(n);
  }
  if (seed_list) {
    const auto& a = c.array(*seed_list, "sweep.seed_list");
    if (a.empty()) c.fail(*seed_list, "sweep.seed_list", "is empty");
    for (std::size_t i = 0; i < a.size(); ++i) {
      long long s = c.integer(*a.get(i), fmt::format("sweep.seed_list[{}]", i));
      if (s < 0) c.fail(*a.get(i), fmt::format("sweep.seed_list[{}]", i), "must be >= 0");
      d.seed_list.push_back(static_cast<std::uint64_t>(s));
    }
  }

  if (auto* n = doc.get("parameter")) {
    if (!n->is_array_of_tables()) c.fail(*n, "parameter", "expected [[parameter]] tables");
    const auto& a = *n->as_array();
    std::set<std::string> keys;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const auto& t = *a.get(k)->as_table();
      long line = line_of(t);
      if (line <= 0 && !t.empty()) line = line_of(t.begin()->second);
      for (auto& p : parse_parameter(c, t, k, line)) {
        if (!keys.insert(p.key).second)
          c.fail(line, fmt::format("parameter[{}].key", k), fmt::format("'{}' is varied twice", p.key));
        d.parameters.push_back(std::move(p));
      }
    }
    if (d.combine == Combine::zip)
      for (std::size_t k = 1; k < d.parameters.size(); ++k)
        if (d.parameters[k].values.size() != d.parameters[0].values.size())
          c.fail(d.parameters[k].line, fmt::format("parameter[{}]", k),
                 fmt::format("combine = \"zip\" needs equal lengths: {} values here, {} in parameter[0]",
                             d.parameters[k].values.size(), d.parameters[0].values.size()));
  }

  const toml::node* outs = doc.get("outputs");
  if (!outs) c.fail(1, "outputs", "missing the [outputs] table (summary = [\"outcome.rotation_deg\", ...])");
  const auto& ot = c.table(*outs, "outputs");
  c.only_keys(ot, "outputs.", {"summary", "trajectory"});
  if (auto* n = ot.get("trajectory")) d.trajectory = c.boolean(*n, "outputs.trajectory");
  const toml::node* summ = ot.get("summary");
  if (!summ)
    c.fail(*outs, "outputs.summary", "missing: the summary.json values to keep, e.g. [\"outcome.rotation_deg\"]");
  const auto& sa = c.array(*summ, "outputs.summary");
  if (sa.empty()) c.fail(*summ, "outputs.summary", "is empty");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const std::string key = fmt::format("outputs.summary[{}]", i);
    OutputDef o{c.str(*sa.get(i), key), line_of(*sa.get(i))};
    if (o.path.empty() || o.path.front() == '.' || o.path.back() == '.' || o.path.find("..") != std::string::npos ||
        o.path.find_first_of(" ,\"\t") != std::string::npos)
      c.fail(*sa.get(i), key, fmt::format("'{}' is not a dotted path like \"outcome.rotation_deg\"", o.path));
    if (!seen.insert(o.path).second) c.fail(*sa.get(i), key, fmt::format("'{}' is listed twice", o.path));
    d.outputs.push_back(o);
  }

  if (auto* n = doc.get("aggregate")) {
    const auto& t = c.table(*n, "aggregate");
    c.only_keys(t, "aggregate.", {"quantiles"});
    if (auto* q = t.get("quantiles")) {
      d.quantiles.clear();
      const auto& a = c.array(*q, "aggregate.quantiles");
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string key = fmt::format("aggregate.quantiles[{}]", i);
        double p = c.real(*a.get(i), key);
        if (p < 0 || p > 1) c.fail(*a.get(i), key, fmt::format("{} is not a probability in [0, 1]", p));
        if (!d.quantiles.empty() && p <= d.quantiles.back()) c.fail(*a.get(i), key, "quantiles must increase");
        d.quantiles.push_back(p);
      }
    }
  }
  // Counted with saturation: a product of value counts can overflow 64 bits and wrap to a small number.
  std::size_t points = 1;
  if (d.combine == Combine::zip) points = d.parameters.empty() ? 1 : d.parameters.front().values.size();
  else
    for (const auto& p : d.parameters) {
      const std::size_t n = p.with_previous ? 1 : p.values.size();
      points = (n != 0 && points > kMaxSweepRuns / n) ? kMaxSweepRuns + 1 : points * n;
    }
  const std::size_t per = d.seeds_per_point();
  if (points > kMaxSweepRuns || (points > 0 && per > kMaxSweepRuns / points))
    c.fail(1, "parameter", fmt::format("more than {} runs", kMaxSweepRuns));
  return d;
}

SweepDef load_sweep_file(const std::string& path) { return parse_sweep(read_text_file(path), path); }

std::vector<Value> point_values(const SweepDef& d, std::size_t point) {
  std::vector<Value> v(d.parameters.size());
  if (d.combine == Combine::zip) {
    for (std::size_t k = 0; k < d.parameters.size(); ++k) v[k] = d.parameters[k].values[point];
    return v;
  }
  // Each factor (a parameter, or a group taken together) is one digit, the last the fastest.
  std::size_t rest = point;
  for (std::size_t end = d.parameters.size(); end > 0;) {
    std::size_t first = end - 1;
    while (first > 0 && d.parameters[first].with_previous) --first;
    const auto n = d.parameters[first].values.size();
    for (std::size_t k = first; k < end; ++k) v[k] = d.parameters[k].values[rest % n];
    rest /= n;
    end = first;
  }
  return v;
}

RunSpec run_spec(const SweepDef& d, std::size_t index) {
  RunSpec r;
  r.index = index;
  const std::size_t per = d.seeds_per_point();
  r.point = index / per;
  r.values = point_values(d, r.point);
  r.seed = d.seed_list.empty() ? derived_seed(d.seed, index) : d.seed_list[index % per];
  for (std::size_t k = 0; k < d.parameters.size(); ++k)
    r.overrides.push_back(d.parameters[k].key + "=" + r.values[k].toml());
  return r;
}

std::string resolve_base_scenario(const SweepDef& d, const std::string& sweep_dir, ScenarioWarnings* warnings) {
  std::string name = d.scenario;
  bool builtin = false;
  for (const auto& b : builtin_scenarios()) builtin = builtin || name == b.name;
  if (!builtin && !std::filesystem::path(name).is_absolute() && !sweep_dir.empty()) {
    std::filesystem::path p = std::filesystem::path(sweep_dir) / name;
    if (std::filesystem::exists(p)) name = p.string();
  }
  try {
    return to_toml(load_scenario(name, d.overrides, warnings), TomlKeys::all);
  } catch (const Error& e) {
    input_error(d.source, d.scenario_line, "sweep.scenario", fmt::format("'{}': {}", d.scenario, e.what()));
  }
}

ScenarioWarnings parameter_warnings(const SweepDef& d, const std::string& base_toml) {
  ScenarioWarnings out;
  for (const auto& p : d.parameters) {
    if (p.values.empty()) continue;
    const std::string set = p.key + "=" + p.values.front().toml();
    ScenarioWarnings w;
    try {
      load_scenario_text(base_toml, "sweep base scenario", {set}, &w);
    } catch (const Error&) {
      continue;  // a value that fails makes its run fail, with the message, when it runs
    }
    for (auto& x : w)
      if (x.source == "--set " + set) out.push_back({d.source, p.line, x.field, std::move(x.message)});
  }
  return out;
}

Scenario run_scenario_of(const std::string& base_toml, const RunSpec& spec) {
  ScenarioWarnings dropped;
  Scenario s = load_scenario_text(base_toml, "sweep base scenario", spec.overrides, &dropped);
  s.run.seed = spec.seed;
  return s;
}

bool same_sweep_in_older_keys(const SweepDef& d, const std::string& base_toml, const std::string& stored_base_toml,
                              const std::string& stored_fingerprint) {
  if (fingerprint(d, stored_base_toml) != stored_fingerprint) return false;
  try {
    ScenarioWarnings dropped;
    return to_toml(load_scenario_text(stored_base_toml, "base_scenario.toml", {}, &dropped), TomlKeys::all) ==
           base_toml;
  } catch (const Error&) {
    return false;
  }
}

std::string fingerprint(const SweepDef& d, const std::string& base_toml) {
  std::string t = base_toml + "\n#sweep\n";
  for (const auto& p : d.parameters) {
    t += (p.with_previous ? "+" : "") + p.key + ":";
    for (const auto& v : p.values) t += v.toml() + ";";
    t += "\n";
  }
  t += fmt::format("combine={} seed={} seeds={} list=", int(d.combine), d.seed, d.seeds);
  for (auto s : d.seed_list) t += std::to_string(s) + ";";
  t += "\noutputs=";
  for (const auto& o : d.outputs) t += o.path + ";";
  t += fmt::format("\ntrajectory={}\n", d.trajectory);
  return fmt::format("{:016x}", fnv1a64(t));
}

}  // namespace gs::sweep
