// SPDX-License-Identifier: MIT
// The warnings of a load: old keys, and settings the finished scenario does not read.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/scenario_fields.h"

namespace gs::scenario_detail {
namespace {

// Which keys the finished scenario reads: "section.key" -> read.
struct Usage {
  std::map<std::string, bool> read_by_key;
  std::string sec;
  bool read = true;
  void section(const char* name, const char*) {
    sec = name;
    read = true;
  }
  void when(bool r) { read = r; }
  void mark(const char* k) { read_by_key[sec + "." + k] = read; }
  void num(const char* k, double&, const char*, double, double) { mark(k); }
  void integer(const char* k, int&, const char*, long, long) { mark(k); }
  void u64(const char* k, unsigned long long&, const char*) { mark(k); }
  void boolean(const char* k, bool&, const char*) { mark(k); }
  void str(const char* k, std::string&, const char*) { mark(k); }
  void list(const char* k, std::vector<double>&, const char*) { mark(k); }
  template <class E>
  void enumeration(const char* k, E&, const EnumNames<E>&, const char*) {
    mark(k);
  }
  bool reads(const std::string& key) const {
    auto it = read_by_key.find(key);
    return it == read_by_key.end() || it->second;
  }
};

}  // namespace

// ---- warnings ----
// After the file and the overrides: an old key that the scenario reads gets a line naming its new
// key; every setting an input gave that the finished scenario does not read (another type's
// table, [kilobot] motion in force mode, noise in lights mode, hysteresis settings while it is
// off, old keys of other types) is summed up in one line per input. A fully resolved file from
// before the controller tables lists all 40 old keys: it gets one line per key its controller
// reads and one line for the rest.
std::vector<ScenarioWarning> warnings_of(const Scenario& s, const Origins& origins,
                                         const std::vector<std::string>& sources) {
  Usage u;
  visit_fields(u, const_cast<Scenario&>(s));
  struct Input {
    std::vector<ScenarioWarning> lines;                // one per key
    std::vector<std::pair<long, std::string>> unread;  // (line, key as written)
    bool old_keys = false;
  };
  std::map<std::string, Input> by_source;
  for (const auto& use : origins.old_keys) {
    Input& in = by_source[use.source];
    in.old_keys = true;
    const std::string* now = nullptr;
    for (const auto& k : use.now)
      if (!now && u.reads(k)) now = &k;
    if (!now) {
      in.unread.push_back({use.line, use.old_key});
      continue;
    }
    std::string also;
    for (const auto& k : use.now)
      if (&k != now) also += (also.empty() ? "" : ", ") + k;
    in.lines.push_back({use.source, use.line, use.old_key,
                        fmt::format("an old key, read as {}{}", *now, also.empty() ? "" : " (and into " + also + ")")});
  }
  for (const auto& [key, o] : origins.of)
    if (!o.old_key && !u.reads(key)) by_source[o.source].unread.push_back({o.line, key});
  const auto& h = s.controller.hysteresis;
  if (h.enabled && h.corner_rule == CornerRule::behind && s.controller.type != ControllerType::pose)
    if (const Origin* o = origins.find("controller.hysteresis.corner_rule"))
      by_source[o->source].lines.push_back(
          {o->source, o->line, o->label,
           fmt::format("\"behind\" needs the push direction that only the pose controller (Alg. 2) states; a \"{}\" "
                       "controller regathers at corner_x_m, corner_y_m, as with \"fixed\"",
                       to_string(s.controller.type))});

  // Per input, in the order they were applied: its lines in file order, then one line for what
  // it set that the scenario does not read.
  const std::string context =
      fmt::format("controller.type = \"{}\", physics.input = \"{}\"", to_string(s.controller.type),
                  s.physics.input == RobotInput::lights ? "lights" : "force");
  std::vector<ScenarioWarning> w;
  for (const auto& src : sources) {
    auto it = by_source.find(src);
    if (it == by_source.end()) continue;
    Input& in = it->second;
    const bool is_set = src.rfind("--set ", 0) == 0;  // an override is one line: no line numbers
    std::stable_sort(in.lines.begin(), in.lines.end(), [](const auto& a, const auto& b) { return a.line < b.line; });
    for (auto& x : in.lines) {
      if (is_set) x.line = 0;
      w.push_back(std::move(x));
    }
    auto& keys = in.unread;
    if (keys.empty()) continue;
    std::sort(keys.begin(), keys.end());
    std::string hint;
    if (in.old_keys && !is_set && src.rfind("builtin:", 0) != 0)
      hint = fmt::format("; `globalswarm scenarios --show {}` prints it with the current keys", src);
    if (keys.size() == 1) {
      w.push_back({src, is_set ? 0 : keys[0].first, keys[0].second,
                   fmt::format("not read by this scenario ({}), ignored{}", context, hint)});
      continue;
    }
    constexpr std::size_t kListed = 6;
    std::string list;
    for (std::size_t i = 0; i < keys.size() && i < kListed; ++i) list += (i ? ", " : "") + keys[i].second;
    if (keys.size() > kListed) list += fmt::format(" and {} more", keys.size() - kListed);
    w.push_back(
        {src, 0, "",
         fmt::format("{} settings not read by this scenario ({}), ignored: {}{}", keys.size(), context, list, hint)});
  }
  return w;
}

}  // namespace gs::scenario_detail
