// loadImage's limits and its check of a PNG's chunks before stb_image sees them: each refusal
// names the file and the limit or the chunk, and a legal file stb_image mishandles still loads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "image/image.h"
#include "tests/support/temp_folder.h"

namespace opensim::image {
namespace {

using TempDir = opensim::testing::TempFolder;

void appendBigEndian32(std::string& s, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 255);
}

// A chunk as it is written; stb_image does not check the CRC, so it is left 0.
std::string chunk(const std::string& type, const std::string& data) {
  std::string s;
  appendBigEndian32(s, static_cast<std::uint32_t>(data.size()));
  s += type + data;
  appendBigEndian32(s, 0);
  return s;
}

std::string pngStart(std::uint32_t width, std::uint32_t height) {
  std::string ihdr;
  appendBigEndian32(ihdr, width);
  appendBigEndian32(ihdr, height);
  ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr);
}

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
  return dir / name;
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    loadImage(file);
  } catch (const ImageError& e) {
    return e.what();
  }
  return "(no error)";
}

void appendLittle32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 255);
}

// A 32-bit BMP (BI_RGB: B, G, R, A a pixel); a negative height stores the rows top-down.
std::string bmp32(int width, int height, const std::string& pixels) {
  std::string s = "BM";
  for (const std::uint32_t v :
       {std::uint32_t(54 + pixels.size()), 0u, 54u, 40u, static_cast<std::uint32_t>(width),
        static_cast<std::uint32_t>(height)})
    appendLittle32(s, v);
  s += std::string("\x01\x00\x20\x00", 4);  // 1 plane, 32 bits
  for (const std::uint32_t v : {0u, std::uint32_t(pixels.size()), 0u, 0u, 0u, 0u})
    appendLittle32(s, v);
  return s + pixels;
}

// fuzz/corpus/png_reader/stb_2gib_from_idat_length: a 62-byte file that made stb_image
// allocate 2 GiB (libFuzzer: out-of-memory, malloc(2147483648)).
TEST(LoadImage, RefusesAChunkDeclaringMoreBytesThanTheFileHolds) {
  TempDir dir;
  std::string bytes = pngStart(1, 1) + chunk("IDAT", "\x78");
  appendBigEndian32(bytes, 1u << 30);
  bytes += "IDAT" + std::string(8, '\0');
  const std::string e = errorOf(write(dir, "long_idat.png", bytes));
  EXPECT_NE(e.find("long_idat.png: corrupt PNG: the IDAT chunk at byte 46 needs 1073741836 "
                   "bytes (12 + its declared 1073741824), the file has 16 from there"),
            std::string::npos)
      << e;
}

TEST(LoadImage, RefusesAFileThatEndsInsideAChunkHeader) {
  TempDir dir;
  const std::string e = errorOf(write(dir, "cut.png", pngStart(1, 1) + std::string(3, '\0')));
  EXPECT_NE(e.find("cut.png: corrupt PNG: the file ends inside the chunk at byte 33"),
            std::string::npos)
      << e;
}

TEST(LoadImage, RefusesADeclaredSizeOverTheLimitFromTheHeader) {
  TempDir dir;
  const std::string e = errorOf(write(dir, "huge.png", pngStart(16000, 16000) + chunk("IEND", "")));
  EXPECT_NE(e.find("huge.png: 16000x16000 pixels is over the limit (16384 a side, 8192x8192"),
            std::string::npos)
      << e;
}

// 8192 x 8192 is within the limit, but 10 bytes cannot inflate to its 256 MiB: refused before
// stb_image allocates for it.
TEST(LoadImage, RefusesImageDataTooShortForTheDeclaredPixels) {
  TempDir dir;
  const std::string bytes =
      pngStart(8192, 8192) + chunk("IDAT", std::string(10, '\x01')) + chunk("IEND", "");
  const std::string e = errorOf(write(dir, "short.png", bytes));
  EXPECT_NE(e.find("short.png: corrupt PNG: 10 bytes of image data cannot hold 8192x8192 pixels "
                   "(268435456 bytes; deflate expands a byte to at most 1032)"),
            std::string::npos)
      << e;
}

// A TGA header (uncompressed RGBA) declaring 8192 x 8192 and 100 bytes of pixels: stb_image
// would allocate 256 MiB and fill it (fuzz/corpus/png_reader/stb_slow_tga_8192x8192).
TEST(LoadImage, RefusesAShortFileDeclaringManyPixels) {
  TempDir dir;
  std::string tga("\0\0\x02", 3);
  tga += std::string(9, '\0');
  tga += std::string("\0\x20\0\x20\x20\x08", 6);  // 8192 x 8192, 32 bits
  const std::string e = errorOf(write(dir, "short.tga", tga + std::string(100, '\x7f')));
  EXPECT_NE(e.find("short.tga: corrupt image: 118 bytes cannot hold 8192x8192 pixels (JPEG, BMP "
                   "and TGA store at most 512 pixels a byte)"),
            std::string::npos)
      << e;
}

// fuzz/corpus/png_reader/stb_slow_bmp_negative_height: stb_image reports a top-down BMP's
// height as negative, which passed the limits; its loader then read 262140 rows (over 25 s).
TEST(LoadImage, RefusesATopDownBmpOverTheLimitByItsMagnitude) {
  TempDir dir;
  const std::string e = errorOf(write(dir, "tall.bmp", bmp32(514, -262140, std::string(6, '\0'))));
  EXPECT_NE(e.find("tall.bmp: 514x262140 pixels is over the limit"), std::string::npos) << e;
}

TEST(LoadImage, ReadsATopDownBmpTopRowFirst) {
  TempDir dir;
  std::string pixels;
  for (int i = 0; i < 16; ++i) pixels += static_cast<char>(i);
  const Image down = loadImage(write(dir, "down.bmp", bmp32(2, -2, pixels)));
  const Image up = loadImage(write(dir, "up.bmp", bmp32(2, 2, pixels)));
  ASSERT_EQ(down.width, 2);
  ASSERT_EQ(down.height, 2);
  const std::uint8_t first[] = {2, 1, 0, 3};  // the file's first pixel, B G R A
  EXPECT_TRUE(std::equal(first, first + 4, down.pixel(0, 0)));
  EXPECT_TRUE(std::equal(first, first + 4, up.pixel(0, 1)));
}

TEST(LoadImage, RefusesAFileOverTheByteLimitBeforeReadingIt) {
  TempDir dir;
  const auto file = write(dir, "big.png", pngStart(1, 1));
  ASSERT_EQ(::truncate(file.c_str(), kMaxImageFileBytes + 1), 0);  // sparse: no disk used
  const std::string e = errorOf(file);
  EXPECT_NE(e.find("big.png: " + std::to_string(kMaxImageFileBytes + 1) +
                   " bytes is over the limit for an image file"),
            std::string::npos)
      << e;
}

// An empty IDAT is legal; stb_image would memcpy its 0 bytes to a null buffer (UBSan's
// nonnull-attribute, fuzz/corpus/png_reader/stb_memcpy_null_zero_length), so it is dropped.
TEST(LoadImage, ReadsAPngWithAnEmptyIdatChunk) {
  TempDir dir;
  Image picture(2, 1);
  for (int i = 0; i < 8; ++i) picture.rgba[size_t(i)] = static_cast<std::uint8_t>(30 * i + 1);
  std::string png = encodePng(picture);
  const size_t idat = png.find("IDAT") - 4;
  ASSERT_NE(png.find("IDAT"), std::string::npos);
  png.insert(idat, chunk("IDAT", ""));
  const Image back = loadImage(write(dir, "empty_idat.png", png));
  EXPECT_EQ(back.width, 2);
  EXPECT_EQ(back.rgba, picture.rgba);
}

}  // namespace
}  // namespace opensim::image
