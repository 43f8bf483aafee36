// PNG screenshots of the window (docs/drive.md).
#pragma once

#include <filesystem>
#include <vector>

namespace iwdsim::window {

/// Writes RGB pixels (top row first) as a PNG, atomically; throws std::runtime_error.
void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<unsigned char>& rgb);

}  // namespace iwdsim::window
