// SPDX-License-Identifier: MIT
// The discrepancies table (reports/discrepancies.toml): the embedded file parses, bad rows are
// errors naming the file, line and key, and docs/discrepancies.md is the Markdown of the file.
#include "reports/discrepancies.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gs::reports {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_discrepancies(text, "d.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Discrepancies, TheEmbeddedFileHasEveryRowFilledIn) {
  const auto& rows = discrepancies();
  ASSERT_GE(rows.size(), 16u);
  EXPECT_EQ(rows[0].topic, "Fig. 2 door length");
  for (const Discrepancy& d : rows) {
    EXPECT_FALSE(d.paper.empty() || d.original.empty() || d.globalswarm.empty()) << d.topic;
    // The table speaks for itself: no pointer to documents outside the repository.
    for (const std::string* s : {&d.topic, &d.paper, &d.original, &d.globalswarm})
      for (const std::string& outside :
           {std::string("reference"), "../" + std::string("shared"), "§" + std::string("6")})
        EXPECT_EQ(s->find(outside), std::string::npos) << d.topic << ": " << *s;
  }
}

TEST(Discrepancies, Fig3RunsEquationSixAndNamesTheBangBangLaw) {
  for (const Discrepancy& d : discrepancies())
    if (d.topic.find("Fig. 3") != std::string::npos) {
      EXPECT_NE(d.globalswarm.find("Fig. 3"), std::string::npos);
      EXPECT_NE(d.globalswarm.find("eq6"), std::string::npos);
      EXPECT_NE(d.globalswarm.find("bang-bang"), std::string::npos);
      return;
    }
  FAIL() << "no Fig. 3 row";
}

TEST(Discrepancies, BadRowsNameTheFileLineAndKey) {
  const std::string ok = "[[discrepancy]]\ntopic = \"a\"\npaper = \"b\"\noriginal = \"c\"\nglobalswarm = \"d\"\n";
  EXPECT_EQ(error_of(ok), "(no error)");
  EXPECT_EQ(parse_discrepancies(ok + ok, "d.toml").size(), 2u);
  std::string e = error_of(ok + "[[discrepancy]]\ntopic = \"x\"\npaper = \"b\"\noriginal = \"c\"\n");
  EXPECT_NE(e.find("d.toml:6: field 'discrepancy[2].globalswarm': is required"), std::string::npos) << e;
  e = error_of(ok + "[[discrepancy]]\ntopic = \"\"\npaper = \"b\"\noriginal = \"c\"\nglobalswarm = \"d\"\n");
  EXPECT_NE(e.find("d.toml:7: field 'discrepancy[2].topic': must not be empty"), std::string::npos) << e;
  e = error_of("[[discrepancy]]\ntopic = \"a\"\npaper = \"b\"\norignal = \"c\"\nglobalswarm = \"d\"\n");
  EXPECT_NE(e.find("d.toml:4: field 'discrepancy[1].orignal': unknown key"), std::string::npos) << e;
  e = error_of("[[discrepancy]]\ntopic = 3\npaper = \"b\"\noriginal = \"c\"\nglobalswarm = \"d\"\n");
  EXPECT_NE(e.find("d.toml:2: field 'discrepancy[1].topic': must be a string"), std::string::npos) << e;
  e = error_of("# nothing here\n");
  EXPECT_NE(e.find("field 'discrepancy': at least one [[discrepancy]] is required"), std::string::npos) << e;
  e = error_of("[[discrepancy]]\ntopic = \"a\n");
  EXPECT_NE(e.find("d.toml:2:"), std::string::npos) << e;
}

TEST(Discrepancies, MarkdownNumbersTheRowsAndEscapesCells) {
  const std::string md = discrepancies_markdown({{"a|b", "two\nlines", "c", "d"}, {"e", "f", "g", "h"}});
  EXPECT_NE(md.find("| # | topic | paper | original | globalswarm |\n|---|---|---|---|---|\n"), std::string::npos);
  EXPECT_NE(md.find("| 1 | a\\|b | two lines | c | d |\n| 2 | e | f | g | h |\n"), std::string::npos) << md;
  EXPECT_EQ(md.rfind("# ", 0), 0u) << "starts with a heading";
}

// docs/discrepancies.md is committed so that the README can link it; it must be the Markdown of
// the current reports/discrepancies.toml. Tests run in the source directory.
TEST(Discrepancies, TheCommittedMarkdownIsUpToDate) {
  const std::string expected = discrepancies_markdown(discrepancies());
  std::string committed;
  ASSERT_NO_THROW(committed = read_file("docs/discrepancies.md")) << "docs/discrepancies.md is missing";
  if (committed == expected) return;
  std::istringstream a(committed), b(expected);
  std::string la, lb;
  int line = 1;
  while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
  FAIL() << "docs/discrepancies.md differs from reports/discrepancies.toml from line " << line
         << "; regenerate it with\n  build/globalswarm discrepancies --out docs/discrepancies.md\n(committed: " << la
         << ")\n(expected:  " << lb << ")";
}

}  // namespace
}  // namespace gs::reports
