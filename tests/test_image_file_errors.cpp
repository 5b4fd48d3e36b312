// Image files that are corrupt, truncated, huge or hold values a density cannot use: refused in
// one line naming the file, before any allocation sized by the header.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/image.h"
#include "core/image_orientation.h"
#include "core/target_distribution.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::string temp_path(const std::string& name) {
    return "/tmp/fsot_img_" + std::to_string(::getpid()) + "_" + name;
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string error_of(const std::string& path) {
    try {
        read_image(path);
    } catch (const Error& e) { return e.what(); }
    return "no error";
}

std::uint32_t crc(const std::string& s) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : s) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

std::string png_chunk(const std::string& type, const std::string& body) {
    return be32(std::uint32_t(body.size())) + type + body + be32(crc(type + body));
}

// zlib stream of stored (uncompressed) blocks: enough to make valid PNG data by hand.
std::string zlib_stored(const std::string& raw) {
    std::string z = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (unsigned char ch : raw) {
        a = (a + ch) % 65521;
        b = (b + a) % 65521;
    }
    z += '\x01';  // final stored block (raw is small)
    const std::uint16_t len = std::uint16_t(raw.size()), nlen = std::uint16_t(~len);
    z += char(len & 0xff);
    z += char(len >> 8);
    z += char(nlen & 0xff);
    z += char(nlen >> 8);
    return z + raw + be32((b << 16) | a);
}

// An 8-bit grey PNG of width x height from `raw` filtered scanlines.
std::string grey_png(std::uint32_t width, std::uint32_t height, const std::string& idat) {
    std::string ihdr = be32(width) + be32(height) + std::string("\x08\x00\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", idat) +
           png_chunk("IEND", "");
}

std::string gradient_rows(int w, int h) {
    std::string raw;
    for (int y = 0; y < h; ++y) {
        raw += '\0';
        for (int x = 0; x < w; ++x) raw += char(16 * x + y);
    }
    return raw;
}

}  // namespace

TEST_CASE("Netpbm headers are validated before the pixels are allocated") {
    const std::string path = temp_path("t.pgm");
    struct Case {
        std::string file, message;
    } cases[] = {
        // maxval 0 used to divide every pixel by zero (926 of 1024 points landed in one pixel)
        {"P5 2 2 0\n\x01\x02\x03\x04", ": bad header: maximum value 0 is not 1 to 65535"},
        {"P5 2 2 70000\n", ": bad header: maximum value 70000 is not 1 to 65535"},
        {"P5 16384 16384 255\n",
         " is 16384 x 16384 pixels; the limit is 67108864 pixels (8192 x 8192), 1048576 a side"},
        {"P5 99999999999 1 255\n", ": bad header: width is out of range"},
        {"P5 0 4 255\n", ": bad header: the size is 0"},
        {"P5 2 2 255\n\x01\x02", ": truncated (4 bytes of pixels expected, 2 present)"},
        {"P5 2 2 100\n\x01\x02\x03\xff",
         ": pixel (1, 1) has value 255, above the maximum value 100"},
        {"P5 2 # a comment\n 2 255 \x01\x02\x03\x04", "no error"},
        {"P5 2 2 255", ": bad header: no white space before the pixels"},
        {"P5 2 x 255\n", ": bad header: expected the height"},
        {"P3 2 2 255\n1 2 3 4", ": not a binary PGM/PPM/PFM file"},
    };
    for (const Case& c : cases) {
        write_bytes(path, c.file);
        INFO(c.file);
        CHECK(error_of(path) ==
              (c.message == "no error" ? c.message : "image '" + path + "'" + c.message));
    }
    std::remove(path.c_str());
}

TEST_CASE("PFM: non-finite pixels are refused and both byte orders are read") {
    const std::string path = temp_path("t.pfm");
    auto pfm = [](const char* scale, std::initializer_list<float> v, bool big) {
        std::string s = std::string("Pf\n2 1\n") + scale + "\n";
        for (float x : v) {
            char b[4];
            std::memcpy(b, &x, 4);
            if (big) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
            s.append(b, 4);
        }
        return s;
    };
    write_bytes(path, pfm("-1.0", {0.25f, INFINITY}, false));
    CHECK(error_of(path) == "image '" + path + "': pixel (1, 0) is not a finite number");
    write_bytes(path, pfm("-1.0", {NAN, 0.5f}, false));
    CHECK(error_of(path) == "image '" + path + "': pixel (0, 0) is not a finite number");
    write_bytes(path, pfm("0", {0.25f, 0.5f}, false));
    CHECK(error_of(path) == "image '" + path + "': bad header: the PFM scale is 0");
    write_bytes(path, pfm("1.0", {0.25f, 0.5f}, true));
    Image big = read_image(path);
    write_bytes(path, pfm("-1.0", {0.25f, 0.5f}, false));
    Image little = read_image(path);
    CHECK(big.pixels == little.pixels);
    CHECK(little.pixels == std::vector<float>{0.25f, 0.5f});
    std::remove(path.c_str());
}

TEST_CASE("an all-black target is refused: there is nothing to sample") {
    const std::string path = temp_path("black.pgm");
    write_bytes(path, std::string("P5 2 2 255\n", 11) + std::string(4, '\0'));
    CHECK_THROWS_WITH(
        TargetDistribution::build(TargetSpec::image(path), 2, "", "classes[0].target"),
        "classes[0].target.path: image '" + path +
            "': channel luminance has zero total density: nothing to sample");
    std::remove(path.c_str());
}

TEST_CASE("image files that are folders or missing say so with the system's reason") {
    const std::string folder = temp_path("folder.png");
    ::mkdir(folder.c_str(), 0700);
    CHECK(error_of(folder) == "image '" + folder + "' is a folder, not a file");
    ::rmdir(folder.c_str());
    CHECK(error_of("/nonexistent/x.png") ==
          "cannot read image '/nonexistent/x.png': No such file or directory");
}

TEST_CASE("an empty image file says so, whatever its extension") {
    for (const char* ext : {".png", ".jpg", ".exr", ".ppm"}) {
        const std::string path = temp_path(std::string("empty") + ext);
        write_bytes(path, "");
        INFO(ext);
        // the decoders said 'Not a PNG file', 'magic number doesn't match', ...
        CHECK(error_of(path) == "cannot read image '" + path + "': the file is empty (0 bytes)");
        std::remove(path.c_str());
    }
}

TEST_CASE("EXIF orientations: each of the 8 shows the stored pixels as a viewer turns them") {
    // 3 x 2, one channel, pixel value 10 y + x:  0  1  2 / 10 11 12
    Image s;
    s.width = 3;
    s.height = 2;
    s.channels = 1;
    s.pixels = {0, 1, 2, 10, 11, 12};
    auto shown = [&](int o) {
        const Image d = shown_upright(s, o);
        std::vector<float> v = d.pixels;
        v.insert(v.begin(), {float(d.width), float(d.height)});
        return v;
    };
    using V = std::vector<float>;
    CHECK(shown(1) == V{3, 2, 0, 1, 2, 10, 11, 12});
    CHECK(shown(0) == shown(1));  // not a valid tag: as stored
    CHECK(shown(9) == shown(1));
    CHECK(shown(2) == V{3, 2, 2, 1, 0, 12, 11, 10});  // mirrored left to right
    CHECK(shown(3) == V{3, 2, 12, 11, 10, 2, 1, 0});  // 180 degrees
    CHECK(shown(4) == V{3, 2, 10, 11, 12, 0, 1, 2});  // mirrored top to bottom
    CHECK(shown(5) == V{2, 3, 0, 10, 1, 11, 2, 12});  // transposed
    CHECK(shown(6) == V{2, 3, 10, 0, 11, 1, 12, 2});  // 90 degrees clockwise
    CHECK(shown(7) == V{2, 3, 12, 2, 11, 1, 10, 0});  // transversed
    CHECK(shown(8) == V{2, 3, 2, 12, 1, 11, 0, 10});  // 90 degrees anticlockwise
}

#ifdef FSOT_HAVE_OIIO
TEST_CASE("PNG files are checked before decoding: size, structure, CRCs and data, in one line") {
    const std::string path = temp_path("t.png");
    const std::string good = grey_png(4, 3, zlib_stored(gradient_rows(4, 3)));
    write_bytes(path, good);
    Image img = read_image(path);
    CHECK(img.width == 4);
    CHECK(img.height == 3);
    CHECK(img.at(1, 2, 0) == Approx((16 + 2) / 255.0));

    // a 74-byte file claiming 100000 x 100000 used to end in bad_alloc
    write_bytes(path, grey_png(100000, 100000, zlib_stored(std::string(10, '\0'))));
    CHECK(error_of(path) == "image '" + path +
                                "' is 100000 x 100000 pixels; the limit is 67108864 pixels (8192 x "
                                "8192), 1048576 a side");
    std::string flipped = good;
    flipped[45] ^= 0x40;  // inside IDAT
    write_bytes(path, flipped);
    CHECK(error_of(path) == "image '" + path + "': corrupt PNG: chunk IDAT has a bad CRC");
    write_bytes(path, good.substr(0, 50));
    CHECK(error_of(path) ==
          "image '" + path +
              "': corrupt PNG: chunk IDAT runs past the end of the file (truncated)");
    write_bytes(path, good.substr(0, good.size() - 12));
    CHECK(error_of(path) ==
          "image '" + path + "': corrupt PNG: the file ends before the end chunk (truncated)");
    // valid CRCs around bad data: libpng would print its own lines; ours is one
    write_bytes(path, grey_png(4, 3, zlib_stored(gradient_rows(4, 2))));
    CHECK(error_of(path) == "cannot read image '" + path +
                                "': corrupt PNG: not enough image data (truncated or corrupt)");
    std::string bad_filter = gradient_rows(4, 3);
    bad_filter[5] = 9;  // row 1's filter type
    write_bytes(path, grey_png(4, 3, zlib_stored(bad_filter)));
    CHECK(error_of(path) ==
          "cannot read image '" + path + "': corrupt PNG: unknown filter type 9 in row 1");
    write_bytes(path, grey_png(4, 3, "\x78\x01garbage!"));
    CHECK(error_of(path).find("cannot read image '" + path +
                              "': corrupt PNG: bad compressed data") == 0);
    for (const std::string& e : {error_of(path)}) CHECK(e.find('\n') == std::string::npos);
    std::remove(path.c_str());
}

TEST_CASE("a truncated JPEG is refused: its decoder fills the missing rows with grey") {
    const std::string path = temp_path("t.jpg");
    const int w = 64, h = 48;
    std::vector<unsigned char> px;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            px.insert(px.end(), {(unsigned char)(4 * x), (unsigned char)(5 * y), 90});
    write_image_8bit(path, w, h, 3, px);
    Image whole = read_image(path);
    CHECK(whole.width == w);
    CHECK(whole.height == h);
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write_bytes(path, bytes.substr(0, bytes.size() / 2));
    // one line, the file named once
    CHECK(error_of(path) ==
          "cannot read image '" + path + "': JPEG error: Premature end of JPEG file");
    std::remove(path.c_str());
}

TEST_CASE("a file that is not the format its name says names the file once") {
    const std::string path = temp_path("text.jpg");
    write_bytes(path, "hello, this is not a jpeg\n");
    // OpenImageIO put the file first ("\"...\" is not a JPEG file"): it was named twice
    CHECK(error_of(path) == "cannot read image '" + path +
                                "': is not a JPEG file, magic number doesn't match (was 0x6865)");
    std::remove(path.c_str());
}

TEST_CASE("a JPEG stored on its side (EXIF orientation 6, phones' portraits) is read upright") {
    // 16 x 8, the left half black, the right half white, as the sensor stored it
    const std::string path = temp_path("side.jpg");
    const int w = 16, h = 8;
    std::vector<unsigned char> px;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) px.push_back(x < w / 2 ? 0 : 255);
    write_image_8bit(path, w, h, 1, px);
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    REQUIRE(bytes.substr(0, 2) == "\xff\xd8");
    // an APP1 Exif segment right after the start of image: one IFD entry, Orientation = 6
    const std::string tiff = std::string("MM\0\x2a\0\0\0\x08", 8) +
                             std::string("\0\x01", 2) +                               // 1 entry
                             std::string("\x01\x12\0\x03\0\0\0\x01\0\x06\0\0", 12) +  // 6
                             std::string("\0\0\0\0", 4);                              // no next
    const std::string exif = std::string("Exif\0\0", 6) + tiff;
    const std::size_t length = exif.size() + 2;
    const std::string app1 =
        std::string("\xff\xe1", 2) + char(length >> 8) + char(length & 0xff) + exif;
    write_bytes(path, bytes.substr(0, 2) + app1 + bytes.substr(2));
    const Image img = read_image(path);
    std::remove(path.c_str());
    // turned 90 degrees clockwise: 8 x 16, the stored left half (black) on top
    REQUIRE(img.width == h);
    REQUIRE(img.height == w);
    CHECK(img.at(4, 2, 0) < 0.1f);
    CHECK(img.at(4, 13, 0) > 0.9f);
}
#endif
