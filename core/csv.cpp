// SPDX-License-Identifier: MIT
#include "core/csv.h"

#include <charconv>
#include <cmath>

#include "core/error.h"

namespace gs {

bool parse_double(std::string_view s, double& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, std::int64_t& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

CsvReader::CsvReader(const std::string& path, std::size_t max_line_bytes)
    : path_(path), in_(path, std::ios::binary), max_line_(max_line_bytes) {
  if (!in_) throw Error(path + ": cannot open");
  std::string h;
  while (read_line(h)) {
    if (h.empty() || h[0] == '#') continue;
    split(h);
    for (auto c : cells_) {
      std::string name(c);
      while (!name.empty() && (name.back() == ' ' || name.back() == '\r')) name.pop_back();
      while (!name.empty() && name.front() == ' ') name.erase(name.begin());
      header_.push_back(name);
    }
    return;
  }
  throw Error(path + ": empty file (no header line)");
}

bool CsvReader::read_line(std::string& out) {
  out.clear();
  char ch;
  bool any = false;
  last_had_lf_ = false;
  while (in_.get(ch)) {
    any = true;
    if (ch == '\n') {
      last_had_lf_ = true;
      break;
    }
    if (ch == '\0') throw Error(input_location(path_, line_ + 1, "") + " binary data (NUL byte) in a text file");
    out.push_back(ch);
    if (out.size() > max_line_)
      throw Error(input_location(path_, line_ + 1, "") + " line longer than " + std::to_string(max_line_) + " bytes");
  }
  if (!any) return false;
  ++line_;
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return true;
}

void CsvReader::split(const std::string& s) {
  cells_.clear();
  std::string_view v(s);
  std::size_t start = 0;
  for (std::size_t i = 0; i <= v.size(); ++i) {
    if (i == v.size() || v[i] == ',') {
      cells_.push_back(v.substr(start, i - start));
      start = i + 1;
    }
  }
}

int CsvReader::find(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvReader::require(std::string_view name) const {
  int i = find(name);
  if (i < 0) throw Error(input_location(path_, 1, "") + " missing column '" + std::string(name) + "'");
  return i;
}

bool CsvReader::next() {
  while (read_line(buf_)) {
    if (buf_.empty() || buf_[0] == '#') continue;
    if (require_lf_ && !last_had_lf_)
      throw Error(input_location(path_, line_, "") +
                  " the last line is cut off (no line feed at its end): "
                  "the file is truncated");
    split(buf_);
    if (cells_.size() != header_.size())
      throw Error(input_location(path_, line_, "") + " expected " + std::to_string(header_.size()) + " cells, found " +
                  std::to_string(cells_.size()));
    return true;
  }
  return false;
}

void CsvReader::fail(int col, const std::string& msg) const {
  input_error(path_, line_, header_[static_cast<std::size_t>(col)], msg);
}

double CsvReader::number(int col) const {
  double v;
  if (!parse_double(cell(col), v)) fail(col, "expected a finite number, found '" + std::string(cell(col)) + "'");
  return v;
}

std::int64_t CsvReader::integer(int col) const {
  std::int64_t v;
  if (!parse_int(cell(col), v)) fail(col, "expected an integer, found '" + std::string(cell(col)) + "'");
  return v;
}

std::optional<double> CsvReader::optional_number(int col) const {
  auto c = cell(col);
  if (c.find_first_not_of(" \t") == std::string_view::npos) return std::nullopt;
  return number(col);
}

}  // namespace gs
