// The PNG reader (image/): any bytes either load as an image of the size stb_image
// reports or raise ImageError naming the file; nothing else (no crash, leak, UB, other throw).
#include <cstdint>
#include <cstdlib>

#include "fuzz/fuzz_input.h"
#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = opensim::fuzz::writeInput("input.png", opensim::fuzz::asText(data, size));
  try {
    const opensim::image::Image image = opensim::image::loadImage(path);
    if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) std::abort();
  } catch (const opensim::image::ImageError&) {
  }
  return 0;
}
