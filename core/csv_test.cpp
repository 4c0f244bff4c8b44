// SPDX-License-Identifier: MIT
#include "core/csv.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"

namespace {
std::string write_tmp(const std::string& name, const std::string& content) {
  std::string p = testing::TempDir() + name;
  std::ofstream(p) << content;
  return p;
}
}  // namespace

TEST(Csv, ReadsColumnsByName) {
  auto p = write_tmp("ok.csv", "t_s,id,x_m\n0.5,3,1.25\n# comment\n1.0,4,-2e-3\n");
  gs::CsvReader r(p);
  int t = r.require("t_s"), id = r.require("id"), x = r.require("x_m");
  ASSERT_TRUE(r.next());
  EXPECT_DOUBLE_EQ(r.number(t), 0.5);
  EXPECT_EQ(r.integer(id), 3);
  ASSERT_TRUE(r.next());
  EXPECT_EQ(r.line(), 4);
  EXPECT_DOUBLE_EQ(r.number(x), -2e-3);
  EXPECT_FALSE(r.next());
}

TEST(Csv, MissingColumnNamesFileAndColumn) {
  auto p = write_tmp("miss.csv", "t_s,id\n0,1\n");
  gs::CsvReader r(p);
  try {
    r.require("x_m");
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("miss.csv:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing column 'x_m'"), std::string::npos) << e.what();
  }
}

TEST(Csv, NanIsAnErrorNamingLineAndField) {
  auto p = write_tmp("nan.csv", "t_s,x_m\n0,1\n1,nan\n");
  gs::CsvReader r(p);
  int x = r.require("x_m");
  ASSERT_TRUE(r.next());
  ASSERT_TRUE(r.next());
  try {
    r.number(x);
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nan.csv:3: field 'x_m':"), std::string::npos) << e.what();
  }
}

TEST(Csv, RaggedRowAndOverlongLineAreErrors) {
  auto p = write_tmp("rag.csv", "a,b\n1,2,3\n");
  gs::CsvReader r(p);
  EXPECT_THROW(r.next(), gs::Error);
  auto q = write_tmp("long.csv", "a\n" + std::string(5000, '1') + "\n");
  gs::CsvReader r2(q, 1024);
  EXPECT_THROW(r2.next(), gs::Error);
}

TEST(Csv, EmptyFileIsAnError) {
  auto p = write_tmp("empty.csv", "");
  EXPECT_THROW(gs::CsvReader r(p), gs::Error);
}
