// SPDX-License-Identifier: MIT
// TOML parsing with syntax errors that name the field.
//
// Why it exists: toml++ reports a syntax error by its position only ("line 3, column 9"), while
// every other bad-input message names the file, the line and the field ("FILE:LINE: field 'F':
// reason", core/error.h). The scenario, sweep and figure loaders parse through parse_toml_text(),
// which finds the field from the error's position: the key on that line ("robots.count"), the
// key whose multi-line value the line continues, or the table header ("[robots]") the line
// belongs to.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <toml++/toml.h>

namespace gs {

/// Parses `text` (read from `source`). A syntax error throws gs::Error
/// "SOURCE:LINE: field 'F': <toml++'s description>", the field left out only when the line lies
/// before any key or header (e.g. binary garbage on line 1). Elements of arrays of tables are
/// numbered from `first_index`, as the loader numbers them in its other messages
/// ("parameter[0].values" in sweeps, "panel[1].series[2].y" in figures).
toml::table parse_toml_text(std::string_view text, const std::string& source, int first_index = 0);

/// The field that line `line` (1-based) of TOML `text` belongs to, as a dotted path: a line
/// holding `key = ...` (bare, quoted or dotted key) under `[a.b]` gives "a.b.key"; a header line
/// `[a.b]` gives "a.b", the n-th `[[a.b]]` "a.b[n]" (n counted from first_index, nested arrays
/// anew in each element); a line inside a multi-line array, inline table or string
/// gives the key whose value it continues; any other line (blank, comment, garbage) gives the
/// header above it. Empty when there is none. A line past the end counts as the last one.
std::string toml_field_at(std::string_view text, std::size_t line, int first_index = 0);

}  // namespace gs
