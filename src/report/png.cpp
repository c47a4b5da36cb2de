// SPDX-License-Identifier: Apache-2.0
#include "report/png.hpp"

#include <zlib.h>

#include <stdexcept>

namespace asmplan {

RgbImage::RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) : width(w), height(h) {
    if (w <= 0 || h <= 0) throw std::invalid_argument("an image needs a positive width and height");
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    for (std::size_t k = 0; k < pixels.size(); k += 3) {
        pixels[k] = r;
        pixels[k + 1] = g;
        pixels[k + 2] = b;
    }
}

namespace {

void put_u32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFF);
}

// A chunk: length, type, data, and the CRC-32 of type and data (PNG section 5.3).
void put_chunk(std::string& out, const char type[4], const std::string& data) {
    put_u32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    out += body;
    put_u32(out,
            static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

}  // namespace

std::string png_bytes(const RgbImage& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
        throw std::invalid_argument("png_bytes: the image's pixels do not match its size");
    // Each row with filter "Up" (type 2): a flat-shaded picture repeats rows, which then compress
    // to almost nothing.
    const std::size_t row = static_cast<std::size_t>(image.width) * 3;
    std::string raw;
    raw.reserve((row + 1) * static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        raw += static_cast<char>(2);
        const std::uint8_t* line = image.at(0, y);
        const std::uint8_t* above = y > 0 ? image.at(0, y - 1) : nullptr;
        for (std::size_t k = 0; k < row; ++k)
            raw += static_cast<char>(static_cast<std::uint8_t>(line[k] - (above ? above[k] : 0)));
    }
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string compressed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(compressed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                  static_cast<uLong>(raw.size()), 9) != Z_OK)
        throw std::runtime_error("png_bytes: zlib could not compress the image");
    compressed.resize(size);
    std::string out = "\x89PNG\r\n\x1a\n";
    std::string header;
    put_u32(header, static_cast<std::uint32_t>(image.width));
    put_u32(header, static_cast<std::uint32_t>(image.height));
    header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, truecolour, deflate, filtering 0, no interlace
    put_chunk(out, "IHDR", header);
    put_chunk(out, "IDAT", compressed);
    put_chunk(out, "IEND", "");
    return out;
}

std::string base64(std::string_view bytes) {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t k = 0; k < bytes.size(); k += 3) {
        const std::size_t left = bytes.size() - k;
        const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])) << 16 |
                                (left > 1 ? static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 1])) << 8 : 0) |
                                (left > 2 ? static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 2])) : 0);
        out += alphabet[(v >> 18) & 63];
        out += alphabet[(v >> 12) & 63];
        out += left > 1 ? alphabet[(v >> 6) & 63] : '=';
        out += left > 2 ? alphabet[v & 63] : '=';
    }
    return out;
}

std::string png_data_uri(const RgbImage& image) { return "data:image/png;base64," + base64(png_bytes(image)); }

}  // namespace asmplan
