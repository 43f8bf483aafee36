// PNG screenshots through stb_image_write (Debian's libstb-dev).
#include "window/png.hpp"

#include <stdexcept>
#include <string>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace iwdsim::window {

void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<unsigned char>& rgb) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  const std::string tmp = file.string() + ".tmp";
  if (!stbi_write_png(tmp.c_str(), width, height, 3, rgb.data(), width * 3))
    throw std::runtime_error("cannot write " + tmp);
  std::filesystem::rename(tmp, file);
}

}  // namespace iwdsim::window
