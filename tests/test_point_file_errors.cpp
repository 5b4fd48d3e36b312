// Point files that are malformed or hostile: refused in one line naming the file, before any
// allocation sized by the file's own header.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/point_io.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::string temp_path(const std::string& name) {
    return "/tmp/fsot_pf_" + std::to_string(::getpid()) + "_" + name;
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string error_of(const std::string& path, int dim = 0) {
    try {
        read_points(path, dim);
    } catch (const Error& e) { return e.what(); }
    return "no error";
}

// A .npy file: magic, version, header length, the header text padded as numpy pads it, data.
std::string npy(const std::string& dict, const std::string& data, int major = 1) {
    std::string header = dict;
    const std::size_t prefix = major == 1 ? 10 : 12;
    header.append((64 - (prefix + header.size() + 1) % 64) % 64, ' ');
    header += '\n';
    std::string out = "\x93NUMPY";
    out += static_cast<char>(major);
    out += '\0';
    const std::size_t len = header.size();
    out += static_cast<char>(len & 0xff);
    out += static_cast<char>((len >> 8) & 0xff);
    if (major > 1) {
        out += static_cast<char>((len >> 16) & 0xff);
        out += static_cast<char>((len >> 24) & 0xff);
    }
    return out + header + data;
}

std::string doubles(std::initializer_list<double> v) {
    std::string s;
    for (double x : v) s.append(reinterpret_cast<const char*>(&x), sizeof x);
    return s;
}

}  // namespace

TEST_CASE("text point files: a NUL byte inside a number is an error, not a shorter number") {
    const std::string path = temp_path("nul.txt");
    write_bytes(path, std::string("0.5 0.25\n0.5\0"
                                  "7 0.25\n",
                                  23));
    CHECK(error_of(path) == path + ":2: '0.5\\x007' is not a number");
    write_bytes(path, "0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9\n");
    CHECK(error_of(path) == path + ":1: 9 coordinates per point, at most 8");
    std::remove(path.c_str());
    const std::string csv = temp_path("nul.csv");
    write_bytes(csv, std::string("index,c,x,y\n0,0.5,0.5\0,0.5\n", 28));
    CHECK(error_of(csv) == csv + ":2: '0.5\\x00' is not a number");
    std::remove(csv.c_str());
}

TEST_CASE(".npy headers are parsed, not searched: shapes, dtypes and sizes are validated") {
    const std::string path = temp_path("p.npy");
    const std::string two = doubles({0.25, 0.5, 0.75, 1.0});
    write_bytes(path, npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }", two));
    PointSet ok = read_points(path);
    CHECK(ok.size() == 2);
    CHECK(ok.dim == 2);
    CHECK(ok.coords[3] == 1.0);
    // version 2 (4-byte header length) and double quotes read the same
    write_bytes(path,
                npy("{\"descr\": \"<f8\", \"fortran_order\": False, \"shape\": (2, 2)}", two, 2));
    CHECK(read_points(path).coords == ok.coords);

    struct Case {
        std::string file, message;
    } cases[] = {
        // (1024, 2^32 + 2) used to be read as 2D points of dimension 2
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1024, 4294967298), }", two),
         ": 4294967298 coordinates per point, at most 8"},
        {npy("{'descr': [('x', '<f8'), ('y', '<f8')], 'fortran_order': False, 'shape': (2,), }",
             two),
         ": bad .npy header: structured dtypes (field lists) are not supported; save a plain (n, "
         "d) array"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (-1, 2), }", two),
         ": bad .npy header: the shape must be a tuple of non-negative integers"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999999999999999, 2), }",
             two),
         ": bad .npy header: a shape dimension is out of range"},
        // a header announcing 2^31 x 8 float64 (128 GiB) in a tiny file: refused before allocating
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2147483648, 8), }", two),
         ": shape (2147483648, 8) needs 137438953472 bytes of float64 data, the file has 32"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2147483649, 2), }", two),
         ": more than 2^31 points"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }", two),
         ": shape (3, 2) needs 48 bytes of float64 data, the file has 32"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2), }", two),
         ": shape (1, 2) needs 16 bytes of float64 data, the file has 32"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }", two),
         ": shape (4,), expected a 2D array (n, d) with n, d >= 1"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (0, 2), }", ""),
         ": shape (0, 2), expected a 2D array (n, d) with n, d >= 1"},
        {npy("{'descr': '>f8', 'fortran_order': False, 'shape': (2, 2), }", two),
         ": dtype '>f8' is not supported (little-endian float64 '<f8' or float32 '<f4')"},
        {npy("{'descr': '|O', 'fortran_order': False, 'shape': (2, 2), }", two),
         ": dtype '|O' is not supported (little-endian float64 '<f8' or float32 '<f4')"},
        {npy("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 2), }", two),
         ": Fortran-ordered arrays are not supported"},
        {npy("{'descr': '<f8', 'shape': (2, 2), }", two),
         ": bad .npy header: the header needs descr, fortran_order and shape"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), 'x': 1}", two),
         ": bad .npy header: unknown header key 'x'"},
        {npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2)", two),
         ": bad .npy header: expected ',' or '}' in the header"},
        {npy("{'descr': '<f8", two), ": bad .npy header: unterminated string"},
        {std::string("\x93NUMPY\x01\x00\xff\xff", 10) + "{}",
         ": truncated .npy header (65535 bytes announced, 2 in the file)"},
        {std::string("\x93NUMPY\x02\x00\x00\x00\x00\x01", 12) + "{}",
         ": .npy header of 16777216 bytes; the limit is 65536"},
        {std::string("\x93NUMPY\x07\x00\x10\x00", 10) + "{}",
         ": .npy format version 7 is not supported (1 to 3)"},
        {"PK\x03\x04 not numpy", ": not a .npy file"},
    };
    for (const Case& c : cases) {
        write_bytes(path, c.file);
        INFO(c.message);
        CHECK(error_of(path) == path + c.message);
    }
    std::remove(path.c_str());
}

TEST_CASE("float32 .npy files are read and checked like float64 ones") {
    const std::string path = temp_path("f4.npy");
    float v[4] = {0.25f, 0.5f, 0.75f, 2.0f};
    write_bytes(path, npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }",
                          std::string(reinterpret_cast<const char*>(v), sizeof v)));
    CHECK(error_of(path) == path + ": point 1: coordinate outside [0, 1]");
    std::remove(path.c_str());
}

TEST_CASE("point files that are folders, unreadable or of too many dimensions are refused") {
    const std::string folder = temp_path("folder.txt");
    ::mkdir(folder.c_str(), 0700);
    CHECK(error_of(folder) == "point file '" + folder + "' is a folder, not a file");
    ::rmdir(folder.c_str());
    CHECK(error_of("/nonexistent/p.csv") ==
          "cannot read point file '/nonexistent/p.csv': No such file or directory");
    const std::string csv = temp_path("wide.csv");
    write_bytes(csv, "x,y,z,w,x4,x5,x6,x7,x8\n");
    CHECK(error_of(csv) == csv + ":1: 9 coordinates per point, at most 8");
    std::remove(csv.c_str());
    const std::string bin = temp_path("p.bin");
    write_bytes(bin, doubles({0.5, 0.5, 0.5}));
    CHECK(error_of(bin, 2) ==
          bin + ": size 24 is not a multiple of 16 bytes (2 float64 per point)");
    write_bytes(bin, "");
    CHECK(error_of(bin, 2) == bin + ": size 0 is not a multiple of 16 bytes (2 float64 per point)");
    std::remove(bin.c_str());
}

TEST_CASE("text and CSV point files: any line ends (LF, CRLF, CR) and a UTF-8 byte order mark") {
    const std::string bom = "\xEF\xBB\xBF";
    struct Case {
        const char* name;
        std::string bytes;
    };
    const Case cases[] = {
        {"lf.txt", "0.1 0.2\n0.3 0.4\n0.5 0.6\n"},
        {"crlf.txt", "0.1 0.2\r\n0.3 0.4\r\n0.5 0.6\r\n"},
        {"cr.txt", "0.1 0.2\r0.3 0.4\r0.5 0.6\r"},  // classic Mac OS
        {"bom.txt", bom + "0.1 0.2\n0.3 0.4\n0.5 0.6\n"},
        {"bom_crlf.txt", bom + "0.1 0.2\r\n0.3 0.4\r\n0.5 0.6"},
        {"lf.csv", "x,y\n0.1,0.2\n0.3,0.4\n0.5,0.6\n"},
        {"cr.csv", "x,y\r0.1,0.2\r0.3,0.4\r0.5,0.6\r"},
        {"bom.csv", bom + "x,y\r\n0.1,0.2\r\n0.3,0.4\r\n0.5,0.6\r\n"},  // Excel's "CSV UTF-8"
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const std::string path = temp_path(c.name);
        write_bytes(path, c.bytes);
        const PointSet p = read_points(path);
        CHECK(p.dim == 2);
        CHECK(p.coords == std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
        std::remove(path.c_str());
    }
    // errors name the line as a text editor counts it, whatever ends the lines
    const std::string cr = temp_path("cr_bad.txt");
    write_bytes(cr, "0.1 0.2\r0.3 0.4\r0.5\r");
    CHECK(error_of(cr) == cr + ":3: 1 coordinates, expected 2");
    write_bytes(cr, "0.1 0.2\r0.3 nan\r");
    CHECK(error_of(cr) == cr + ": line 2: NaN coordinate");
    const std::string csv = temp_path("cr_bad.csv");
    write_bytes(csv, bom + "x,y\r0.1,0.2\r0.3\r");
    CHECK(error_of(csv) == csv + ":3: 1 cells, the header has 2");
    // a byte order mark is skipped only at the start of the file
    write_bytes(cr, "0.1 0.2\n" + bom + "0.3 0.4\n");
    CHECK(error_of(cr).find(cr + ":2: '") == 0);
    std::remove(cr.c_str());
    std::remove(csv.c_str());
}
