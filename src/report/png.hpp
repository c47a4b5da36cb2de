// SPDX-License-Identifier: Apache-2.0
// RGB pictures as PNG files (ISO/IEC 15948, 8-bit truecolour, compressed with zlib), and as data:
// URIs, for the pictures a self-contained page embeds.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace asmplan {

struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // row by row from the top, three bytes per pixel

    RgbImage() = default;
    RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b);
    std::uint8_t* at(int x, int y) {
        return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
    }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
    }
};

/// The PNG file's bytes. Throws std::invalid_argument for an empty image or one whose pixels do
/// not match its size.
std::string png_bytes(const RgbImage& image);

/// RFC 4648 base64, with padding.
std::string base64(std::string_view bytes);

/// "data:image/png;base64,..."
std::string png_data_uri(const RgbImage& image);

}  // namespace asmplan
