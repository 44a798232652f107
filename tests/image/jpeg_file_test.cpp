// loadImage's check of a JPEG's segments before stb_image reads them (image/jpeg_check.h): a
// Huffman table of more than 256 codes, and a scan reading a table no segment defined, are
// refused naming the file and the segment; a JPEG built the same way with its tables loads.
#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>

#include "image/image.h"
#include "tests/support/temp_folder.h"

namespace opensim::image {
namespace {

using TempDir = opensim::testing::TempFolder;

std::string segment(int marker, const std::string& body) {
  const size_t length = body.size() + 2;
  return std::string{'\xFF', char(marker), char(length >> 8), char(length & 255)} + body;
}

// A Huffman table (class 0 DC, 1 AC) with `codes` codes of 8 bits, all for symbol 0.
std::string huffmanTable(int tableClass, int table, int codes) {
  std::string counts(16, '\0');
  counts[7] = char(codes > 255 ? 255 : codes);
  counts[8] = char(codes > 255 ? codes - 255 : 0);
  return segment(
      0xC4, std::string{char(tableClass << 4 | table)} + counts + std::string(size_t(codes), '\0'));
}

// An 8 x 8 grey baseline JPEG: one block, DC difference 0 and end-of-block, each a 1-bit code
// (two 0 bits, then 1s to the byte) of the tables given; `scanTables` is the SOS's DC << 4 | AC,
// `quantTable` the frame's table for the one component.
std::string greyJpeg(const std::string& tables, int scanTables = 0x00, int quantTable = 0) {
  std::string oneCode(16, '\0');
  oneCode[0] = 1;
  const std::string quant = segment(0xDB, std::string(1, '\0') + std::string(64, '\x01'));
  const std::string frame = segment(0xC0, std::string{8, 0, 8, 0, 8, 1, 1, 0x11, char(quantTable)});
  const std::string scan = segment(0xDA, std::string{1, 1, char(scanTables), 0, 63, 0});
  return std::string("\xFF\xD8", 2) + quant + frame + tables + scan + "\x3F" + "\xFF\xD9";
}

std::string oneCodeTables() {
  std::string counts(16, '\0');
  counts[0] = 1;
  return segment(0xC4, std::string(1, '\x00') + counts + std::string(1, '\0')) +
         segment(0xC4, std::string(1, '\x10') + counts + std::string(1, '\0'));
}

std::string errorOf(const TempDir& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
  try {
    loadImage(dir / name);
  } catch (const ImageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LoadJpeg, AJpegWithItsTablesLoads) {
  TempDir dir;
  std::ofstream(dir / "grey.jpg", std::ios::binary) << greyJpeg(oneCodeTables());
  const Image image = loadImage(dir / "grey.jpg");
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(image.pixel(x, y)[0], 128) << x << "," << y;  // DC 0: mid-grey
      EXPECT_EQ(image.pixel(x, y)[3], 255);
    }
}

// fuzz/corpus/png_reader/stb_dht_over_256_codes: stb_image wrote the code lengths of every
// listed code into its 257-entry table (UBSan: index 257 out of bounds for 'stbi_uc[257]').
TEST(LoadJpeg, RefusesAHuffmanTableOfMoreThan256Codes) {
  TempDir dir;
  // SOI (2) + DQT (69) + SOF0 (13): the DHT starts at byte 84.
  const std::string e = errorOf(dir, "dht.jpg", greyJpeg(huffmanTable(1, 0, 257)));
  EXPECT_EQ(e, (dir / "dht.jpg").string() +
                   ": corrupt JPEG: a Huffman table (DHT) lists 257 codes; a table holds at most "
                   "256 (the segment at byte 84)");
  EXPECT_EQ(errorOf(dir, "dht256.jpg", greyJpeg(oneCodeTables() + huffmanTable(1, 1, 256))),
            "(no error)");  // 256 is a full table (an unused one here)
}

// stb_image would decode with the table's never-initialised memory (its indexes past the
// arrays): every table a scan reads must be defined before it.
TEST(LoadJpeg, RefusesAScanReadingATableNoSegmentDefines) {
  TempDir dir;
  const std::string dcOnly = oneCodeTables().substr(0, 22);
  EXPECT_NE(errorOf(dir, "ac.jpg", greyJpeg(dcOnly))
                .find("ac.jpg: corrupt JPEG: the scan (SOS) reads component 1 with AC Huffman "
                      "table 0, which no segment before it defines (the segment at byte 106)"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "dc1.jpg", greyJpeg(oneCodeTables(), 0x10))
                .find("with DC Huffman table 1, which no segment"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "quant.jpg", greyJpeg(oneCodeTables(), 0x00, 2))
                .find("with quantization table 2, which no segment"),
            std::string::npos);
}

// Huffman table counts: `codes[i]` codes of length i + 1.
std::string counts(std::initializer_list<std::pair<int, int>> lengthsAndCodes) {
  std::string c(16, '\0');
  for (const auto& [length, n] : lengthsAndCodes) c[size_t(length - 1)] = char(n);
  return c;
}

// A grey JPEG `width` x 8 with the given tables and entropy-coded data.
std::string greyJpegWith(int width, const std::string& quant, const std::string& dcTable,
                         const std::string& acTable, const std::string& data) {
  const std::string frame = segment(0xC0, std::string{8, 0, 8, 0, char(width), 1, 1, 0x11, 0});
  const std::string scan = segment(0xDA, std::string{1, 1, 0x00, 0, 63, 0});
  return std::string("\xFF\xD8", 2) + segment(0xDB, quant) + frame +
         segment(0xC4, std::string(1, '\x00') + dcTable) +
         segment(0xC4, std::string(1, '\x10') + acTable) + scan + data + "\xFF\xD9";
}

// stb_image's bit reader, when a marker cuts the data short, consumes bits it does not have
// and then shifts by 32 (UBSan: "shift exponent 32 is too large"). Here a 9-bit DC code and an
// 8-bit AC code with 15 magnitude bits use the 4 data bytes up; then the AC table's 1-bit
// code (a 7-bit magnitude) is read from no bits at all.
TEST(LoadJpeg, RefusesScanDataEndingAtAMarkerBeforeItsCodes) {
  TempDir dir;
  const std::string quant = std::string(1, '\0') + std::string(64, '\x01');
  const std::string dc = counts({{9, 1}}) + std::string(1, '\x00');           // 000000000: 0
  const std::string ac = counts({{1, 1}, {8, 1}}) + std::string("\x07\x0F");  // 0: 7, 10000000: 15
  const std::string e =
      errorOf(dir, "short.jpg", greyJpegWith(8, quant, dc, ac, std::string("\x00\x40\x00\x00", 4)));
  EXPECT_NE(e.find("short.jpg: corrupt JPEG: the scan (SOS): its data ends at a marker 8 bits "
                   "short of the codes decoded from it (stb_image then shifts by 32)"),
            std::string::npos)
      << e;
}

// Two blocks of DC difference +32767 sum to 65534, which stb_image multiplies by the 16-bit
// quantization step 65535 in an int (UBSan: signed integer overflow).
TEST(LoadJpeg, RefusesADcSumWhoseProductWithItsStepOverflows) {
  TempDir dir;
  std::string quant = "\x10\xFF\xFF";  // 16-bit table 0, DC step 65535
  for (int i = 1; i < 64; ++i) quant += std::string("\x00\x01", 2);
  const std::string dc = counts({{1, 1}}) + std::string(1, '\x0F');  // 0: 15 magnitude bits
  const std::string ac = counts({{1, 1}}) + std::string(1, '\x00');  // 0: end of block
  // 0 111111111111111 0 (+32767, EOB), twice, then 1s to the byte; 0xFF bytes stuffed.
  const std::string data("\x7F\xFF\x00\x3F\xFF\x00\xBF", 7);
  const std::string e = errorOf(dir, "dc.jpg", greyJpegWith(16, quant, dc, ac, data));
  EXPECT_NE(e.find("dc.jpg: corrupt JPEG: the scan (SOS): a DC coefficient (65534) times 65535 "
                   "overflows an int"),
            std::string::npos)
      << e;
  // One block of it is 32767 x 65535, within an int: it loads.
  EXPECT_EQ(errorOf(dir, "dc1.jpg", greyJpegWith(8, quant, dc, ac, data.substr(0, 3) + "\x7F")),
            "(no error)");
}

// Legal files of each kind stb_image reads (fuzz/corpus/png_reader/, made by Pillow):
// baseline 4:4:4, progressive 4:2:0, progressive grey, CMYK. The check decodes every scan of
// them as stb_image does and lets them all through.
TEST(LoadJpeg, BaselineProgressiveGreyAndCmykFilesLoad) {
  for (const char* name :
       {"baseline444.jpg", "progressive420.jpg", "grey_progressive.jpg", "cmyk.jpg"}) {
    const Image image =
        loadImage(std::string(OPENSIM_SOURCE_DIR "/fuzz/corpus/png_reader/") + name);
    EXPECT_EQ(image.width, 19) << name;
    EXPECT_EQ(image.height, 13) << name;
  }
}

}  // namespace
}  // namespace opensim::image
