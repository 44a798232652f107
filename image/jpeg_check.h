// A JPEG checked before stb_image reads it. Debian 12's stb_image (2.27+, git 2022-09-08)
// trusts what a corrupt file can break, and no newer one can be used here:
// - a Huffman table (DHT) listing more than 256 codes overruns its 257-entry size list
//   (stbi__build_huffman; found by fuzz_png_reader, fuzz/corpus/png_reader/stb_dht_over_256_codes);
// - a scan (SOS) reading with a Huffman or quantization table no segment defined reads the
//   never-initialised table, whose garbage indexes past its arrays;
// - the scan data, decoded, can end at a marker bits before the decoder stops reading, whose
//   bit reader then shifts by 32 or more, or sum DC differences past an int (jpeg_entropy.h).
// The check walks the file exactly as stb_image does (the same bytes, zeros past the end, its
// fill bytes and restart markers, its decoding of every scan without the pixels) and throws
// where stb_image would go on to undefined behaviour; what stb_image refuses on its own it
// leaves to stb_image, which says why.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace opensim::image {

// Called with the frame's width and height before anything is sized from them; throws to
// refuse them.
using SizeCheck = std::function<void(int width, int height)>;

// Throws ImageError ("NAME: corrupt JPEG: ...", with the segment's byte offset) for a DHT
// over 256 codes, a scan using a table not yet defined, or scan data stb_image would decode
// into undefined behaviour. Bytes not starting with a JPEG's SOI marker are not a JPEG to
// stb_image and pass.
void checkJpegSegments(std::string_view bytes, const std::string& name, const SizeCheck& checkSize);

}  // namespace opensim::image
