#include "image/png_text.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace opensim::image {
namespace {

constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::uint32_t crc32(const std::uint8_t* data, size_t n, std::uint32_t crc = 0) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t readBigEndian(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

void appendBigEndian(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}

// Offset of the chunk after the one at `at` (length, type, data, CRC), checked against the end.
size_t nextChunk(std::span<const std::uint8_t> png, size_t at) {
  if (at + 12 > png.size()) throw ImageError("PNG truncated inside a chunk header");
  const size_t end = at + 12 + readBigEndian(&png[at]);
  if (end > png.size()) throw ImageError("PNG truncated inside a chunk");
  return end;
}

void requireSignature(std::span<const std::uint8_t> png) {
  if (png.size() < kSignature.size() ||
      !std::equal(kSignature.begin(), kSignature.end(), png.begin())) {
    throw ImageError("not a PNG (no PNG signature)");
  }
}

}  // namespace

std::vector<std::uint8_t> withTextChunks(std::span<const std::uint8_t> png,
                                         const std::vector<TextChunk>& chunks) {
  requireSignature(png);
  const size_t ihdr = kSignature.size();
  const size_t afterIhdr = nextChunk(png, ihdr);
  if (std::memcmp(&png[ihdr + 4], "IHDR", 4) != 0) throw ImageError("PNG does not start with IHDR");
  std::vector<std::uint8_t> out(png.begin(), png.begin() + std::ptrdiff_t(afterIhdr));
  for (const auto& c : chunks) {
    const bool keywordOk = !c.keyword.empty() && c.keyword.size() <= 79 &&
                           c.keyword.front() != ' ' && c.keyword.back() != ' ' &&
                           std::all_of(c.keyword.begin(), c.keyword.end(), [](char ch) {
                             const auto u = static_cast<unsigned char>(ch);
                             return (u >= 32 && u <= 126) || u >= 161;
                           });
    if (!keywordOk)
      throw ImageError("tEXt keyword '" + c.keyword + "': expected 1-79 printable characters");
    if (c.text.find('\0') != std::string::npos)
      throw ImageError("tEXt " + c.keyword + ": text holds a NUL byte");
    std::vector<std::uint8_t> body = {'t', 'E', 'X', 't'};
    body.insert(body.end(), c.keyword.begin(), c.keyword.end());
    body.push_back(0);
    body.insert(body.end(), c.text.begin(), c.text.end());
    appendBigEndian(out, std::uint32_t(body.size() - 4));
    out.insert(out.end(), body.begin(), body.end());
    appendBigEndian(out, crc32(body.data(), body.size()));
  }
  out.insert(out.end(), png.begin() + std::ptrdiff_t(afterIhdr), png.end());
  return out;
}

std::vector<TextChunk> readTextChunks(std::span<const std::uint8_t> png) {
  requireSignature(png);
  std::vector<TextChunk> found;
  for (size_t at = kSignature.size(); at < png.size();) {
    const size_t next = nextChunk(png, at);
    if (std::memcmp(&png[at + 4], "tEXt", 4) == 0) {
      const char* data = reinterpret_cast<const char*>(&png[at + 8]);
      const std::string body(data, next - at - 12);
      const size_t nul = body.find('\0');
      if (nul == std::string::npos) throw ImageError("tEXt chunk without a keyword separator");
      found.push_back({body.substr(0, nul), body.substr(nul + 1)});
    }
    at = next;
  }
  return found;
}

void writePngWithText(const std::filesystem::path& path, const Image& image,
                      const std::vector<TextChunk>& chunks) {
  const std::string png = encodePng(image, path.string());
  const auto bytes =
      withTextChunks({reinterpret_cast<const std::uint8_t*>(png.data()), png.size()}, chunks);
  writePngBytes(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

}  // namespace opensim::image
