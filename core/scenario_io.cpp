// SPDX-License-Identifier: MIT
// Scenario <-> TOML: the reader and the writer of the field list in scenario_fields.h, and the
// public load_scenario*() and to_toml().
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/scenario.h"
#include "core/scenario_fields.h"
#include "core/toml_parse.h"
#include "core/toml_text.h"

namespace gs {

using namespace scenario_detail;

namespace {

// ---- writer ----
struct Writer {
  TomlKeys keys = TomlKeys::read;
  std::ostringstream out;
  std::string header;  // the section's header, printed before its first written field
  bool read = true;
  void section(const char* name, const char* comment) {
    header = fmt::format("\n[{}]{}\n", name, *comment ? std::string("  # ") + comment : "");
    read = true;
  }
  void when(bool r) { read = r; }
  void line(const char* key, const std::string& value, const std::string& comment) {
    if (!read && keys == TomlKeys::read) return;
    out << header;
    header.clear();
    std::string l = fmt::format("{} = {}", key, value);
    if (!comment.empty()) l = fmt::format("{:<40} # {}", l, comment);
    out << l << "\n";
  }
  void num(const char* k, double& x, const char* unit, double, double) { line(k, toml_double(x), unit); }
  void integer(const char* k, int& x, const char* c, long, long) { line(k, std::to_string(x), c); }
  void u64(const char* k, unsigned long long& x, const char* c) { line(k, std::to_string(x), c); }
  void boolean(const char* k, bool& x, const char* c) { line(k, x ? "true" : "false", c); }
  void str(const char* k, std::string& x, const char* c) { line(k, toml_string(x), c); }
  void list(const char* k, std::vector<double>& x, const char* c) {
    std::string v = "[";
    for (std::size_t i = 0; i < x.size(); ++i) v += (i ? ", " : "") + toml_double(x[i]);
    line(k, v + "]", c);
  }
  template <class E>
  void enumeration(const char* k, E& x, const EnumNames<E>& names, const char* c) {
    for (auto& [e, n] : names.names)
      if (e == x) line(k, toml_string(n), c);
  }
};

// ---- reader ----
struct Reader {
  Reader(const toml::table& doc, const std::string& src, Origins& o) : root(doc), source(src), origins(o) {}
  const toml::table& root;
  std::string source;
  Origins& origins;
  std::string sec;
  const toml::table* table = nullptr;
  const toml::table* controller = nullptr;  // [controller], where old flat keys live
  std::set<std::string> known;              // "section.key" and section names
  std::string label;                        // the key being read, as written (messages)

  std::string why() const {
    auto it = range_reasons().find(label);
    return it == range_reasons().end() ? std::string() : ": " + it->second;
  }
  long line_of(const toml::node& n) const { return static_cast<long>(n.source().begin.line); }
  [[noreturn]] void fail(const toml::node& n, const std::string& msg) const {
    input_error(source, line_of(n), label, msg);
  }

  void section(const char* name, const char*) {
    sec = name;
    known.insert(sec);
    table = nullptr;
    const toml::node* n = root.at_path(name).node();
    if (n) {
      table = n->as_table();
      if (!table) input_error(source, line_of(*n), sec, "expected a table [" + sec + "]");
    }
    if (sec == "controller") {
      controller = table;
      for (const auto& k : old_keys()) known.insert(std::string("controller.") + k.old_key);
    }
  }
  void when(bool) {}
  // The value of `key` in this section: its own, or the old flat [controller] key read into it.
  const toml::node* get(const char* key) {
    const std::string field = sec + "." + key;
    known.insert(field);
    label = field;
    const toml::node* n = table ? table->get(key) : nullptr;
    if (auto it = old_key_of().find(field); it != old_key_of().end() && controller) {
      if (const toml::node* old = controller->get(it->second)) {
        const std::string old_label = "controller." + it->second;
        if (n)
          input_error(source, line_of(*n), field,
                      fmt::format("also set by the old key {} (line {}); keep one of them", old_label, line_of(*old)));
        n = old;
        label = old_label;
        origins.used_old_key(source, line_of(*n), old_label, field);
      }
    }
    if (n) origins.set(field, source, line_of(*n), label, label != field);
    return n;
  }
  void num(const char* k, double& x, const char*, double lo, double hi) {
    auto* n = get(k);
    if (!n) return;
    double v;
    if (auto f = n->as_floating_point()) v = f->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else fail(*n, fmt::format("expected a number, found {}", type_name(*n)));
    if (!std::isfinite(v)) fail(*n, "must be finite (found nan or inf)");
    if (v < lo || v > hi) fail(*n, fmt::format("{} is out of range [{}, {}]{}", toml_double(v), lo, hi, why()));
    x = v;
  }
  void integer(const char* k, int& x, const char*, long lo, long hi) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, fmt::format("expected an integer, found {}", type_name(*n)));
    long long v = i->get();
    if (v < lo || v > hi) fail(*n, fmt::format("{} is out of range [{}, {}]{}", v, lo, hi, why()));
    x = static_cast<int>(v);
  }
  void u64(const char* k, unsigned long long& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) fail(*n, fmt::format("expected an integer, found {}", type_name(*n)));
    if (i->get() < 0) fail(*n, "must not be negative");
    x = static_cast<unsigned long long>(i->get());
  }
  void boolean(const char* k, bool& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto b = n->as_boolean();
    if (!b) fail(*n, fmt::format("expected true or false, found {}", type_name(*n)));
    x = b->get();
  }
  void str(const char* k, std::string& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto s = n->as_string();
    if (!s) fail(*n, fmt::format("expected a string, found {}", type_name(*n)));
    x = s->get();
  }
  void list(const char* k, std::vector<double>& x, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto a = n->as_array();
    if (!a) fail(*n, fmt::format("expected an array of numbers, found {}", type_name(*n)));
    std::vector<double> out;
    for (auto& e : *a) {
      double v;
      if (auto f = e.as_floating_point()) v = f->get();
      else if (auto i = e.as_integer()) v = static_cast<double>(i->get());
      else fail(e, "expected an array of numbers");
      if (!std::isfinite(v)) fail(e, "must be finite (found nan or inf)");
      out.push_back(v);
    }
    x = std::move(out);
  }
  template <class E>
  void enumeration(const char* k, E& x, const EnumNames<E>& names, const char*) {
    auto* n = get(k);
    if (!n) return;
    auto s = n->as_string();
    std::string allowed;
    for (auto& [e, nm] : names.names) allowed += (allowed.empty() ? "" : ", ") + std::string("\"") + nm + "\"";
    if (!s) fail(*n, "expected one of " + allowed);
    for (auto& [e, nm] : names.names)
      if (s->get() == nm) {
        x = e;
        return;
      }
    for (auto& [nm, instead] : names.removed)
      if (s->get() == nm) fail(*n, instead);
    fail(*n, "unknown value \"" + s->get() + "\"; expected one of " + allowed);
  }
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date or time";
    }
  }
  // Reports the first key of the document that no field claimed.
  void check_unknown(const toml::table& t, const std::string& prefix) {
    for (auto& [key, node] : t) {
      std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      if (!known.count(path)) input_error(source, line_of(node), path, "unknown key");
      if (auto sub = node.as_table()) check_unknown(*sub, path);
    }
  }
};

void apply(const toml::table& doc, const std::string& source, Scenario& s, Origins& origins) {
  Reader r{doc, source, origins};
  visit_fields(r, s);
  r.check_unknown(doc, "");
}

void deliver(std::vector<ScenarioWarning>&& w, ScenarioWarnings* sink) {
  if (sink) {
    for (auto& x : w) sink->push_back(std::move(x));
    return;
  }
  for (const auto& x : w) fmt::print(stderr, "globalswarm: warning: {}\n", x.text());
  std::fflush(stderr);
}

}  // namespace

std::string ScenarioWarning::text() const { return input_location(source, line, field) + " " + message; }

std::optional<Pose> goal_pose(const ControllerDef& c) {
  if (c.type == ControllerType::pose) return Pose{c.pose.x_m, c.pose.y_m, c.pose.theta_rad};
  if (c.type == ControllerType::pose_naive) return Pose{c.pose_naive.x_m, c.pose_naive.y_m, c.pose_naive.theta_rad};
  return std::nullopt;
}

Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides, ScenarioWarnings* warnings) {
  Scenario s;
  Origins origins;
  std::vector<std::string> sources = {source};
  apply(parse_toml_text(text, source), source, s, origins);
  // A pose file in the old flat [controller] format predates the steered Alg. 2: unless it names
  // a variant, it meant the default of its time, "extended", and runs as it did then.
  if (s.controller.type == ControllerType::pose && !origins.old_keys.empty() &&
      !origins.find("controller.pose.variant"))
    s.controller.pose.variant = PoseVariant::extended;
  for (const auto& o : overrides) {
    auto eq = o.find('=');
    std::string src = "--set " + o;
    if (eq == std::string::npos || eq == 0) throw Error(src + ": expected KEY=VALUE");
    std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    toml::table doc;
    try {
      doc = toml::parse(key + " = " + value, src);
    } catch (const toml::parse_error&) {
      doc = parse_toml_text(key + " = " + toml_string(value), src);  // a bare word is a string
    }
    apply(doc, src, s, origins);
    sources.push_back(src);
  }
  validate(s, source, origins);
  deliver(warnings_of(s, origins, sources), warnings);
  return s;
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides,
                            ScenarioWarnings* warnings) {
  const std::string text = read_text_file(path);
  // An empty file is most likely a truncated one: do not run the defaults in its name.
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(path + ": empty file (no settings at all; a truncated or unsaved scenario?)");
  return load_scenario_text(text, path, overrides, warnings);
}

Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides,
                       ScenarioWarnings* warnings) {
  for (const auto& b : builtin_scenarios())
    if (name_or_path == b.name)
      return load_scenario_text(b.toml, std::string("builtin:") + b.name, overrides, warnings);
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".toml") == std::string::npos) {
    std::string names;
    for (const auto& b : builtin_scenarios()) names += std::string(names.empty() ? "" : ", ") + b.name;
    throw Error(fmt::format("unknown scenario '{}': not a built-in ({}) and not a .toml path", name_or_path, names));
  }
  return load_scenario_file(name_or_path, overrides, warnings);
}

std::string to_toml(const Scenario& s, TomlKeys keys) {
  Writer w;
  w.keys = keys;
  w.out << "# globalswarm scenario (fully resolved"
        << (keys == TomlKeys::read ? "; only what this scenario reads" : ", every key") << "). Units are in the key\n"
        << "# names; angles in radians, counter-clockwise from +x; the world frame is y up.\n";
  visit_fields(w, const_cast<Scenario&>(s));
  return w.out.str();
}

const char* to_string(ControllerType t) {
  for (auto& [e, n] : kController.names)
    if (e == t) return n;
  return "?";
}

}  // namespace gs
