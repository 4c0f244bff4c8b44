// SPDX-License-Identifier: MIT
// Where the paper's text, the authors' original simulations and globalswarm differ
// (reports/discrepancies.toml): the report's table, and docs/discrepancies.md.
//
// Why it exists: the differences are stated once, in one file, and every page that lists them is
// generated from it: the report's HTML table and the Markdown page the README links. The
// Markdown page is committed; a test regenerates it and fails when the committed copy differs
// (`globalswarm discrepancies --out docs/discrepancies.md` rewrites it).
#pragma once

#include <string>
#include <vector>

namespace gs::reports {

/// One row: a topic and what each of the three says about it.
struct Discrepancy {
  std::string topic;
  std::string paper;        ///< the paper's text
  std::string original;     ///< the original simulation code and its data
  std::string globalswarm;  ///< what globalswarm does
};

/// Parses a discrepancies file: [[discrepancy]] tables with the four keys, each required and
/// non-empty. Throws gs::Error "SOURCE:LINE: field 'KEY': why" on a syntax error, a missing,
/// empty or unknown key, or a file without rows.
std::vector<Discrepancy> parse_discrepancies(const std::string& toml_text, const std::string& source);

/// The embedded reports/discrepancies.toml, parsed on first use.
const std::vector<Discrepancy>& discrepancies();

/// The text of the embedded reports/discrepancies.toml.
const char* discrepancies_toml();

/// docs/discrepancies.md: a heading, a line on where it comes from, and the rows as a Markdown
/// table numbered from 1 (the report's numbering). '|' in a cell is escaped, a newline becomes
/// a space.
std::string discrepancies_markdown(const std::vector<Discrepancy>& rows);

}  // namespace gs::reports
