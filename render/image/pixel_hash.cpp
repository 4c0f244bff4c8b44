// SPDX-License-Identifier: MIT
// pixel_sha256: SHA-256 (OpenSSL libcrypto EVP, Debian libssl-dev) of "WxH:" followed by the
// RGB bytes of the image, rows top-down, alpha dropped. Example: a 2x1 image with pixels
// (255,0,0) (0,0,255) hashes the 10 bytes "2x1:" FF 00 00 00 00 FF.
#include <openssl/evp.h>

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/image/image.h"

namespace gs::render {

std::string pixel_sha256(const Image& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  if (image.pixels.size() != n * image.channels || (image.channels != 3 && image.channels != 4))
    throw Error("pixel_sha256: inconsistent image (" + std::to_string(image.width) + "x" +
                std::to_string(image.height) + "x" + std::to_string(image.channels) + ", " +
                std::to_string(image.pixels.size()) + " bytes)");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw Error("pixel_sha256: cannot initialise SHA-256");
  const std::string prefix = std::to_string(image.width) + "x" + std::to_string(image.height) + ":";
  EVP_DigestUpdate(ctx.get(), prefix.data(), prefix.size());
  if (image.channels == 3) {
    EVP_DigestUpdate(ctx.get(), image.pixels.data(), image.pixels.size());
  } else {
    std::vector<unsigned char> rgb(static_cast<std::size_t>(image.width) * 3);
    for (int y = 0; y < image.height; ++y) {
      const std::uint8_t* src = image.row(y);
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c) rgb[3 * x + c] = src[4 * x + c];
      EVP_DigestUpdate(ctx.get(), rgb.data(), rgb.size());
    }
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx.get(), md, &len) != 1) throw Error("pixel_sha256: SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

}  // namespace gs::render
