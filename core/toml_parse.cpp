// SPDX-License-Identifier: MIT
// toml_field_at() is a line scanner, not a TOML parser: it knows just enough of the syntax
// (headers, keys, strings, brackets, comments) to tell which key or table a line of a document
// that toml++ refused belongs to. It never fails: on text it cannot make sense of it names the
// last header it saw, or nothing.
#include "core/toml_parse.h"

#include <map>
#include <vector>

#include "core/error.h"

namespace gs {
namespace {

bool bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

void skip_blanks(std::string_view t, std::size_t& i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t')) ++i;
}

std::string join(const std::string& table, const std::string& key) { return table.empty() ? key : table + "." + key; }

// Reads a key at t[i] (bare or quoted parts, joined by dots) into `key`; false if there is none.
// Quoted parts with control or non-ASCII bytes are not taken (they would garble the message).
bool read_key(std::string_view t, std::size_t& i, std::string& key, std::vector<std::string>* parts = nullptr) {
  key.clear();
  if (parts) parts->clear();
  for (;;) {
    skip_blanks(t, i);
    std::size_t from = i;
    if (i < t.size() && (t[i] == '"' || t[i] == '\'')) {
      const char quote = t[i++];
      from = i;
      while (i < t.size() && t[i] != quote) {
        if (static_cast<unsigned char>(t[i]) < 0x20 || static_cast<unsigned char>(t[i]) >= 0x7f) return false;
        if (quote == '"' && t[i] == '\\') ++i;
        ++i;
      }
      if (i >= t.size()) return false;
      key += (key.empty() ? "" : ".") + std::string(t.substr(from, i - from));
      if (parts) parts->emplace_back(t.substr(from, i - from));
      ++i;
    } else {
      while (i < t.size() && bare_key_char(t[i])) ++i;
      if (i == from) return false;
      key += (key.empty() ? "" : ".") + std::string(t.substr(from, i - from));
      if (parts) parts->emplace_back(t.substr(from, i - from));
    }
    skip_blanks(t, i);
    if (i < t.size() && t[i] == '.') {
      ++i;
      continue;
    }
    return true;
  }
}

// What the scan carries from line to line.
struct ScanState {
  int first_index = 0;                  // the number of an array of tables' first element
  int multiline = 0;                    // inside a multi-line string: 1 = """, 2 = '''
  int depth = 0;                        // open [ and { of a value
  std::string table;                    // the last header, with element numbers: "panel[1].series[2]"
  std::string value_key;                // the key whose value is being read
  std::map<std::string, int> elements;  // arrays of tables seen ("panel.series"): elements so far

  // The header [name] or [[name]] (array = true) as a path with element numbers.
  std::string header(const std::vector<std::string>& parts, bool array) {
    std::string plain, path;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      plain += (k ? "." : "") + parts[k];
      path += (k ? "." : "") + parts[k];
      const bool last = k + 1 == parts.size();
      if (array && last) {
        // A new element: the arrays nested in the previous one start again.
        for (auto it = elements.lower_bound(plain + "."); it != elements.end() && it->first.rfind(plain + ".", 0) == 0;)
          it = elements.erase(it);
        ++elements[plain];
      }
      auto it = elements.find(plain);
      if (it != elements.end()) path += "[" + std::to_string(first_index + it->second - 1) + "]";
    }
    return path;
  }
};

// Follows strings, brackets and comments through the value part t[i..] of one line.
void scan_value(std::string_view t, std::size_t i, ScanState& s) {
  while (i < t.size()) {
    if (s.multiline) {
      const char q = s.multiline == 1 ? '"' : '\'';
      if (s.multiline == 1 && t[i] == '\\') {
        i += 2;
        continue;
      }
      if (t.substr(i, 3) == std::string(3, q)) {
        s.multiline = 0;
        i += 3;
        continue;
      }
      ++i;
      continue;
    }
    const char c = t[i];
    if (c == '#') return;
    if (c == '"' || c == '\'') {
      if (t.substr(i, 3) == std::string(3, c)) {
        s.multiline = c == '"' ? 1 : 2;
        i += 3;
        continue;
      }
      for (++i; i < t.size() && t[i] != c; ++i)
        if (c == '"' && t[i] == '\\') ++i;
      ++i;
      continue;
    }
    if (c == '[' || c == '{') ++s.depth;
    if ((c == ']' || c == '}') && s.depth > 0) --s.depth;
    ++i;
  }
}

// The field of one line (see toml_field_at), updating the state for the lines after it.
std::string scan_line(std::string_view t, ScanState& s) {
  if (s.multiline || s.depth > 0) {
    const std::string field = s.value_key.empty() ? s.table : s.value_key;
    scan_value(t, 0, s);
    return field;
  }
  std::size_t i = 0;
  skip_blanks(t, i);
  std::string key;
  if (i < t.size() && t[i] == '[') {
    const bool array = i + 1 < t.size() && t[i + 1] == '[';
    i += array ? 2 : 1;
    std::vector<std::string> parts;
    if (read_key(t, i, key, &parts)) s.table = s.header(parts, array);
    s.value_key.clear();
    return s.table;
  }
  if (!read_key(t, i, key)) return s.table;
  if (i < t.size() && t[i] == '=') {
    s.value_key = join(s.table, key);
    scan_value(t, i + 1, s);
    return s.value_key;
  }
  // A key cut off before its '=' still names the field; a word followed by anything else does not.
  if (i == t.size() || t[i] == '#' || t[i] == '\r') return join(s.table, key);
  return s.table;
}

}  // namespace

std::string toml_field_at(std::string_view text, std::size_t line, int first_index) {
  if (line == 0) return {};
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  ScanState s;
  s.first_index = first_index;
  std::string field;
  std::size_t begin = 0;
  for (std::size_t n = 1; n <= line; ++n) {
    const std::size_t end = text.find('\n', begin);
    std::string_view l = text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    field = scan_line(l, s);
    if (end == std::string_view::npos) break;  // a line past the end counts as the last one
    begin = end + 1;
  }
  return field;
}

toml::table parse_toml_text(std::string_view text, const std::string& source, int first_index) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    input_error(source, static_cast<long>(line), toml_field_at(text, line, first_index), std::string(e.description()));
  }
}

}  // namespace gs
