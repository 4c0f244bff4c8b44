// SPDX-License-Identifier: MIT
// toml_field_at(): which field a line of a TOML document belongs to, for syntax errors
// (the loaders' catalogues check the whole message; these check the scanner's cases one by one).
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/toml_parse.h"

namespace gs {
namespace {

TEST(TomlFieldAt, KeysHeadersAndContinuations) {
  const std::string t =
      "# comment\n"                            // 1
      "top = 1\n"                              // 2
      "[robots]\n"                             // 3
      "count = 12\n"                           // 4
      "  \"radius m\" = 0.2\n"                 // 5
      "grid . x0_m = 2\n"                      // 6
      "\n"                                     // 7
      "[controller.orientation]  # eq. (6)\n"  // 8
      "targets_rad = [\n"                      // 9
      "  1.0, # ]\n"                           // 10
      "  \"]\", 2.0,\n"                        // 11
      "]\n"                                    // 12
      "after = { a = [1,\n"                    // 13
      "  2] }\n"                               // 14
      "text = '''\n"                           // 15
      "[not.a.header]\n"                       // 16
      "'''\n"                                  // 17
      "junk line here\n";                      // 18
  EXPECT_EQ(toml_field_at(t, 1), "");
  EXPECT_EQ(toml_field_at(t, 2), "top");
  EXPECT_EQ(toml_field_at(t, 3), "robots");
  EXPECT_EQ(toml_field_at(t, 4), "robots.count");
  EXPECT_EQ(toml_field_at(t, 5), "robots.radius m");
  EXPECT_EQ(toml_field_at(t, 6), "robots.grid.x0_m");
  EXPECT_EQ(toml_field_at(t, 7), "robots");
  EXPECT_EQ(toml_field_at(t, 8), "controller.orientation");
  EXPECT_EQ(toml_field_at(t, 9), "controller.orientation.targets_rad");
  EXPECT_EQ(toml_field_at(t, 10), "controller.orientation.targets_rad");
  EXPECT_EQ(toml_field_at(t, 11), "controller.orientation.targets_rad");  // the "]" in a string does not close it
  EXPECT_EQ(toml_field_at(t, 12), "controller.orientation.targets_rad");
  EXPECT_EQ(toml_field_at(t, 14), "controller.orientation.after");
  EXPECT_EQ(toml_field_at(t, 16), "controller.orientation.text");  // inside a multi-line string, not a header
  EXPECT_EQ(toml_field_at(t, 17), "controller.orientation.text");
  EXPECT_EQ(toml_field_at(t, 18), "controller.orientation");
  EXPECT_EQ(toml_field_at(t, 99), "controller.orientation");  // past the end: the last line
  EXPECT_EQ(toml_field_at(t, 0), "");
}

TEST(TomlFieldAt, ArraysOfTablesAreNumbered) {
  const std::string t =
      "[[panel]]\n"           // 1
      "  [[panel.series]]\n"  // 2
      "  y = 1\n"             // 3
      "  [[panel.series]]\n"  // 4
      "  y = 2\n"             // 5
      "[[panel]]\n"           // 6
      "  [[panel.series]]\n"  // 7
      "  y = 3\n"             // 8
      "  [panel.axis]\n"      // 9
      "  min = 0\n";          // 10
  EXPECT_EQ(toml_field_at(t, 1, 1), "panel[1]");
  EXPECT_EQ(toml_field_at(t, 3, 1), "panel[1].series[1].y");
  EXPECT_EQ(toml_field_at(t, 5, 1), "panel[1].series[2].y");
  EXPECT_EQ(toml_field_at(t, 8, 1), "panel[2].series[1].y");  // nested arrays start again
  EXPECT_EQ(toml_field_at(t, 10, 1), "panel[2].axis.min");
  EXPECT_EQ(toml_field_at(t, 5, 0), "panel[0].series[1].y");
}

TEST(TomlFieldAt, GarbageNamesNothingUnreadable) {
  EXPECT_EQ(toml_field_at("\x01\x02 = 3\n", 1), "");
  EXPECT_EQ(toml_field_at("[a]\n\"\x01\" = 3\n", 2), "a");
  EXPECT_EQ(toml_field_at("\xEF\xBB\xBFkey = @\n", 1), "key");  // after a byte order mark
  EXPECT_EQ(toml_field_at("a = \"unterminated\nb = 2\n", 2), "b");
}

TEST(ParseTomlText, SyntaxErrorNamesFileLineAndField) {
  try {
    (void)parse_toml_text("[robots]\ncount = 12\nradius_m = 0.2.1\n", "s.toml");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.toml:3: field 'robots.radius_m': ", 0), 0u) << e.what();
  }
  EXPECT_EQ(parse_toml_text("[robots]\ncount = 12\n", "s.toml")["robots"]["count"].value_or(0), 12);
}

}  // namespace
}  // namespace gs
