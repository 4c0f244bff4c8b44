// SPDX-License-Identifier: MIT
#include "core/html.h"

#include <gtest/gtest.h>

namespace gs {
namespace {

TEST(HtmlEscape, ReplacesTheFourSpecialCharacters) {
  EXPECT_EQ(html_escape(R"(a<b & "c" 'd'>)"), "a&lt;b &amp; &quot;c&quot; 'd'&gt;");
}

TEST(HtmlEscape, LeavesOtherTextAndUtf8Alone) {
  EXPECT_EQ(html_escape("θ = 60° — run/door_1"), "θ = 60° — run/door_1");
  EXPECT_EQ(html_escape(""), "");
}

TEST(HtmlEscape, EscapesAnAlreadyEscapedEntityAgain) {
  // Input is text, never markup: "&amp;" is shown literally, so its '&' is escaped.
  EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");
}

}  // namespace
}  // namespace gs
