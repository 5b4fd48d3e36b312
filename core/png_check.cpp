#include "core/png_check.h"

#include <array>
#include <cstring>

#include "core/error.h"

namespace fsot {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// CRC-32 as PNG defines it (ISO 3309, reflected polynomial 0xEDB88320), one table lookup a byte.
std::uint32_t crc32(const unsigned char* p, std::size_t n) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

std::uint32_t big_endian(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           p[3];
}

bool valid_depth(int colour, int depth) {
    switch (colour) {
    case 0: return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3: return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2:
    case 4:
    case 6: return depth == 8 || depth == 16;
    default: return false;
    }
}

}  // namespace

std::vector<std::uint64_t> PngLayout::scanline_lengths() const {
    const int samples = colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1;
    const std::uint64_t bits = std::uint64_t(samples) * std::uint64_t(bit_depth);
    auto row = [&](std::uint64_t columns) { return 1 + (columns * bits + 7) / 8; };
    std::vector<std::uint64_t> rows;
    if (!interlaced) {
        rows.assign(height, row(width));
        return rows;
    }
    // Adam7: pass p covers columns x0 + k dx and rows y0 + k dy
    const int x0[7] = {0, 4, 0, 2, 0, 1, 0}, dx[7] = {8, 8, 4, 4, 2, 2, 1};
    const int y0[7] = {0, 0, 4, 0, 2, 0, 1}, dy[7] = {8, 8, 8, 4, 4, 2, 2};
    for (int p = 0; p < 7; ++p) {
        const std::uint64_t cols =
            width > std::uint32_t(x0[p]) ? (width - x0[p] + dx[p] - 1) / dx[p] : 0;
        const std::uint64_t lines =
            height > std::uint32_t(y0[p]) ? (height - y0[p] + dy[p] - 1) / dy[p] : 0;
        if (cols == 0) continue;
        for (std::uint64_t y = 0; y < lines; ++y) rows.push_back(row(cols));
    }
    return rows;
}

bool looks_like_png(const unsigned char* data, std::size_t size) {
    return size >= 8 && std::memcmp(data, kSignature, 8) == 0;
}

PngLayout check_png(const unsigned char* data, std::size_t size, const std::string& name) {
    auto fail = [&](const std::string& what) -> void {
        throw Error(name + ": corrupt PNG: " + what);
    };
    if (!looks_like_png(data, size)) fail("no PNG signature");
    PngLayout layout;
    bool header = false, palette = false, image_data = false, transparency = false;
    int colour = 0;
    std::size_t at = 8;
    for (;;) {
        if (size - at < 12)
            fail(at == size ? "the file ends before the end chunk (truncated)" : "truncated chunk");
        const std::uint32_t length = big_endian(data + at);
        const unsigned char* type = data + at + 4;
        std::string kind(reinterpret_cast<const char*>(type), 4);
        for (char ch : kind)
            if (!((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z')))
                fail("a chunk has an invalid type");
        if (length > 0x7fffffffu || length > size - at - 12)
            fail("chunk " + kind + " runs past the end of the file (truncated)");
        const unsigned char* body = type + 4;
        if (crc32(type, length + 4) != big_endian(body + length))
            fail("chunk " + kind + " has a bad CRC");
        if (!header && kind != "IHDR") fail("the first chunk is " + kind + ", not IHDR");
        if (kind == "IHDR") {
            if (header) fail("two IHDR chunks");
            if (length != 13) fail("IHDR has the wrong length");
            header = true;
            layout.width = big_endian(body);
            layout.height = big_endian(body + 4);
            const int depth = body[8];
            colour = body[9];
            layout.bit_depth = depth;
            layout.colour_type = colour;
            layout.interlaced = body[12] == 1;
            if (layout.width == 0 || layout.height == 0 || layout.width > 0x7fffffffu ||
                layout.height > 0x7fffffffu)
                fail("bad image size " + std::to_string(layout.width) + " x " +
                     std::to_string(layout.height));
            if (!valid_depth(colour, depth))
                fail("colour type " + std::to_string(colour) + " with bit depth " +
                     std::to_string(depth));
            if (body[10] != 0 || body[11] != 0 || body[12] > 1)
                fail("unknown compression, filter or interlace method");
        } else if (kind == "PLTE") {
            if (image_data) fail("PLTE after the image data");
            if (length == 0 || length % 3 != 0 || length > 768) fail("PLTE has a bad length");
            palette = true;
        } else if (kind == "tRNS") {
            transparency = true;
        } else if (kind == "IDAT") {
            if (colour == 3 && !palette) fail("a palette image without PLTE before its data");
            image_data = true;
            layout.image_data.push_back({static_cast<std::size_t>(body - data), length});
        } else if (kind == "IEND") {
            if (!image_data) fail("no image data (IDAT)");
            break;
        } else if (kind[0] >= 'A' && kind[0] <= 'Z') {
            fail("unknown critical chunk " + kind);
        }
        at += 12 + length;
    }
    switch (colour) {
    case 0: layout.channels = transparency ? 2 : 1; break;
    case 4: layout.channels = 2; break;
    case 2:
    case 3: layout.channels = transparency ? 4 : 3; break;
    default: layout.channels = 4; break;
    }
    return layout;
}

}  // namespace fsot
