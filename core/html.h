// SPDX-License-Identifier: MIT
// Escaping for text placed into HTML, SVG and XML documents (reports, plots, golden-test pages,
// fit reports). One implementation, so that every page escapes the same characters.
#pragma once

#include <string>
#include <string_view>

namespace gs {

/// `text` with &, <, > and " replaced by their character references: safe as element content and
/// inside a double-quoted attribute value (the only quoting the project's pages use).
std::string html_escape(std::string_view text);

}  // namespace gs
