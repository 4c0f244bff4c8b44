// SPDX-License-Identifier: MIT
#include "reports/discrepancies.h"

#include <fmt/core.h>

#include <toml++/toml.h>

#include "core/toml_parse.h"
#include "reports/toml_reader.h"

namespace gs::reports {

std::vector<Discrepancy> parse_discrepancies(const std::string& text, const std::string& source) {
  const TomlReader r(source);
  const toml::table doc = parse_toml_text(text, source, 1);
  r.known(doc, {"discrepancy"}, "");
  const auto rows = r.tables(doc, "discrepancy", "");
  if (rows.empty()) r.fail(&doc, "discrepancy", "at least one [[discrepancy]] is required");
  std::vector<Discrepancy> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const toml::table& t = *rows[i];
    const std::string p = fmt::format("discrepancy[{}].", i + 1);
    r.known(t, {"topic", "paper", "original", "globalswarm"}, p);
    out.push_back(
        {r.text(t, "topic", p), r.text(t, "paper", p), r.text(t, "original", p), r.text(t, "globalswarm", p)});
  }
  return out;
}

const std::vector<Discrepancy>& discrepancies() {
  static const std::vector<Discrepancy> rows = parse_discrepancies(discrepancies_toml(), "reports/discrepancies.toml");
  return rows;
}

namespace {

std::string markdown_cell(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n' || c == '\r') o += ' ';
    else o += c;
  }
  return o;
}

}  // namespace

std::string discrepancies_markdown(const std::vector<Discrepancy>& rows) {
  std::string md =
      "# Where the paper, the original simulations and globalswarm differ\n\n"
      "Generated from `reports/discrepancies.toml` by `globalswarm discrepancies --out docs/discrepancies.md`; "
      "do not edit it by hand (a test fails when this file and the TOML disagree). The figure report shows the same "
      "table.\n\n"
      "\"Paper\" is the text of Shahrokhi & Becker (CASE 2016); \"original\" is the authors' browser simulations "
      "and the data they plotted; \"globalswarm\" is what this project does.\n\n"
      "| # | topic | paper | original | globalswarm |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Discrepancy& d = rows[i];
    md += fmt::format("| {} | {} | {} | {} | {} |\n", i + 1, markdown_cell(d.topic), markdown_cell(d.paper),
                      markdown_cell(d.original), markdown_cell(d.globalswarm));
  }
  return md;
}

}  // namespace gs::reports
