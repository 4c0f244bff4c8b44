// SPDX-License-Identifier: MIT
#include "hardware/light_mask.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace gs::hardware {
namespace {

TEST(LightMask, NamesToMaskAndBack) {
  EXPECT_EQ(parse_light_names("N"), 0x01);
  EXPECT_EQ(parse_light_names("N,NE"), 0x03);
  EXPECT_EQ(parse_light_names(" nw , s "), 0x90);
  EXPECT_EQ(parse_light_names("N,E,S,W"), 0x55);
  EXPECT_EQ(parse_light_names(""), 0x00);
  EXPECT_EQ(light_names(0x55), "N,E,S,W");
  EXPECT_EQ(light_names(0xff), "N,NE,E,SE,S,SW,W,NW");
  EXPECT_EQ(light_names(0), "");
  for (int m = 0; m < 256; ++m) EXPECT_EQ(parse_light_names(light_names(std::uint8_t(m))), m);
  EXPECT_THROW(parse_light_names("N,X"), gs::Error);
  EXPECT_THROW(parse_light_names("N,,E"), gs::Error);
  try {
    parse_light_names("NNE");
    FAIL();
  } catch (const gs::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'NNE'"), std::string::npos);
  }
}

TEST(LightMask, MaskValues) {
  EXPECT_EQ(parse_mask_value("5"), 5);
  EXPECT_EQ(parse_mask_value("0x05"), 5);
  EXPECT_EQ(parse_mask_value("0XFF"), 255);
  EXPECT_EQ(parse_mask_value("255"), 255);
  EXPECT_THROW(parse_mask_value("256"), gs::Error);
  EXPECT_THROW(parse_mask_value("0x100"), gs::Error);
  EXPECT_THROW(parse_mask_value("-1"), gs::Error);
  EXPECT_THROW(parse_mask_value("0x"), gs::Error);
  EXPECT_THROW(parse_mask_value(""), gs::Error);
  EXPECT_THROW(parse_mask_value("5a"), gs::Error);
}

TEST(LightMask, DirectionsAndNearestLight) {
  auto n = light_direction(0), e = light_direction(2), sw = light_direction(5);
  EXPECT_NEAR(n[0], 0, 1e-12);
  EXPECT_NEAR(n[1], 1, 1e-12);
  EXPECT_NEAR(e[0], 1, 1e-12);
  EXPECT_NEAR(e[1], 0, 1e-12);
  EXPECT_NEAR(sw[0], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sw[1], -std::sqrt(0.5), 1e-12);
  for (int k = 0; k < 8; ++k) {
    auto d = light_direction(k);
    EXPECT_EQ(nearest_light(d[0], d[1]), k);
  }
  EXPECT_EQ(nearest_light(1.0, 0.3), 2);    // 16.7 deg above east: E
  EXPECT_EQ(nearest_light(1.0, 0.5), 1);    // 26.6 deg: NE
  EXPECT_EQ(nearest_light(-0.1, -1.0), 4);  // S
  EXPECT_EQ(nearest_light(-1.0, 0.9), 7);   // NW
}

}  // namespace
}  // namespace gs::hardware
