#include "core/point_io.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/finest_class.h"
#include "core/printable.h"
#include "core/read_file.h"
#include "core/tile_export.h"

namespace fsot {
namespace {

std::string extension(const std::string& path) {
    auto dot = path.find_last_of('.');
    auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return e;
}

// A class's name, or "class t" when it has none (the scene format's default).
std::string class_label(const Scene& scene, int t) {
    const std::string& name = scene.classes[t].name;
    return name.empty() ? "class " + std::to_string(t) : name;
}

std::string coordinate_name(int k) {
    static const char* names[] = {"x", "y", "z", "w"};
    return k < 4 ? names[k] : "x" + std::to_string(k);
}

void check_value(double v, const std::string& path, const std::string& where) {
    if (std::isnan(v)) throw Error(path + ": " + where + ": NaN coordinate");
    if (!std::isfinite(v)) throw Error(path + ": " + where + ": infinite coordinate");
    if (v < 0.0 || v > 1.0) throw Error(path + ": " + where + ": coordinate outside [0, 1]");
}

void write_text(std::ostream& out, const PointSet& p) {
    char buf[32];
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int k = 0; k < p.dim; ++k) {
            std::snprintf(buf, sizeof buf, "%.17g", p.at(i, k));
            out << buf << (k + 1 < p.dim ? ' ' : '\n');
        }
    }
}

// A CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

void write_csv(std::ostream& out, const PointSet& p, const Scene& scene) {
    const bool pixel = scene.points.coordinate == ClassCoordinate::Pixel;
    // index scenes name each point's finest class (for a colour stippling: its ink)
    const bool classes = !pixel && p.size() == scene.points.count && !scene.classes.empty();
    const std::vector<int> finest = classes ? finest_classes(scene) : std::vector<int>{};
    out << (pixel ? "index,pixel_x,pixel_y,sample" : "index,c");
    for (int k = 0; k < p.dim; ++k) out << ',' << coordinate_name(k);
    if (classes) out << ",class";
    out << '\n';
    char buf[32];
    for (std::size_t i = 0; i < p.size(); ++i) {
        out << i;
        if (pixel) {
            std::size_t spp = scene.points.spp, T = scene.points.tile, pix = i / spp;
            out << ',' << pix % T << ',' << pix / T << ',' << i % spp;
        } else {
            std::snprintf(buf, sizeof buf, "%.17g", scene.index_coordinate(i));
            out << ',' << buf;
        }
        for (int k = 0; k < p.dim; ++k) {
            std::snprintf(buf, sizeof buf, "%.17g", p.at(i, k));
            out << ',' << buf;
        }
        if (classes) {
            const int t = finest[i];
            out << ','
                << (t < 0 ? std::string("\"\"")
                          : csv_cell(class_label(scene, t)));  // "": in no class
        }
        out << '\n';
    }
}

void write_npy(std::ostream& out, const PointSet& p) {
    std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" +
                         std::to_string(p.size()) + ", " + std::to_string(p.dim) + "), }";
    // magic (6) + version (2) + header length (2) + header, padded with spaces to 64 bytes, '\n'
    std::size_t total = 10 + header.size() + 1;
    header.append((64 - total % 64) % 64, ' ');
    header += '\n';
    const std::uint16_t len = static_cast<std::uint16_t>(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    char lb[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
    out.write(lb, 2);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(p.coords.data()),
              static_cast<std::streamsize>(p.coords.size() * sizeof(double)));
}

// Cells of one line; double-quoted cells (RFC 4180) may hold the separator.
std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                cur += '"', ++i;
            else if (c == '"')
                quoted = false;
            else
                cur += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!line.empty() && line.back() != sep) out.push_back(cur);
    return out;
}

std::string at_line(const std::string& name, std::size_t line) {
    return name + ":" + std::to_string(line);
}

// The whole token must be a number: strtod stops at a NUL byte, which must not end it early.
double parse_number(const std::string& token, const std::string& name, std::size_t line) {
    const char* s = token.c_str();
    const char* last = s + token.size();
    while (last > s && (last[-1] == ' ' || last[-1] == '\r' || last[-1] == '\t')) --last;
    char* end = nullptr;
    double v = std::strtod(s, &end);
    if (end == s || end != last)
        throw Error(at_line(name, line) + ": '" + printable(token, 41) + "' is not a number");
    return v;
}

void check_dimension(std::uint64_t dim, const std::string& where) {
    if (dim > static_cast<std::uint64_t>(kMaxDimension))
        throw Error(where + ": " + std::to_string(dim) + " coordinates per point, at most " +
                    std::to_string(kMaxDimension));
}

void check_count(std::size_t n, const std::string& name) {
    if (n > static_cast<std::size_t>(kMaxPoints)) throw Error(name + ": more than 2^31 points");
}

// The lines of a text or CSV file, whatever ends them: LF, CRLF or a lone CR (classic Mac OS,
// and some spreadsheet exports: a whole file read as one line made 'N coordinates per point, at
// most 8'); a UTF-8 byte order mark before the first line (Windows editors) is not part of it.
class Lines {
  public:
    explicit Lines(std::istream& in) : in_(in) {}
    bool next(std::string& line) {
        while (pending_.empty()) {
            std::string raw;
            if (!std::getline(in_, raw)) return false;
            if (number_ == 0 && !started_ && raw.compare(0, 3, "\xEF\xBB\xBF") == 0)
                raw.erase(0, 3);
            started_ = true;
            // pieces between CRs; a CR that ends the line (CRLF) starts no new one
            std::size_t from = 0;
            for (std::size_t cr; (cr = raw.find('\r', from)) != std::string::npos; from = cr + 1)
                pending_.push_back(raw.substr(from, cr - from));
            if (from < raw.size() || from == 0) pending_.push_back(raw.substr(from));
        }
        line = std::move(pending_.front());
        pending_.pop_front();
        ++number_;
        return true;
    }
    std::size_t number() const { return number_; }

  private:
    std::istream& in_;
    std::deque<std::string> pending_;
    std::size_t number_ = 0;
    bool started_ = false;
};

PointSet read_text(std::istream& in, const std::string& name) {
    PointSet p;
    p.dim = 0;
    std::string line;
    std::size_t lineno = 0;
    Lines lines(in);
    while (lines.next(line)) {
        lineno = lines.number();
        if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        std::istringstream s(line);
        std::string tok;
        int count = 0;
        while (s >> tok) {
            double v = parse_number(tok, name, lineno);
            check_value(v, name, "line " + std::to_string(lineno));
            p.coords.push_back(v);
            ++count;
            check_dimension(static_cast<std::uint64_t>(count), at_line(name, lineno));
        }
        if (p.dim == 0)
            p.dim = count;
        else if (count != p.dim)
            throw Error(at_line(name, lineno) + ": " + std::to_string(count) +
                        " coordinates, expected " + std::to_string(p.dim));
        check_count(p.size(), name);
    }
    if (p.dim == 0) throw Error(name + ": no points");
    return p;
}

PointSet read_csv(std::istream& in, const std::string& name) {
    std::string line;
    Lines lines(in);
    if (!lines.next(line)) throw Error(name + ": empty file");
    auto header = split(line, ',');
    std::vector<int> columns;
    for (std::size_t c = 0; c < header.size(); ++c) {
        std::string h = header[c];
        while (!h.empty() && (h.back() == '\r' || h.back() == ' ')) h.pop_back();
        if (h == coordinate_name(static_cast<int>(columns.size())))
            columns.push_back(static_cast<int>(c));
    }
    if (columns.empty()) throw Error(name + ":1: no coordinate columns (expected x, y, ...)");
    check_dimension(columns.size(), name + ":1");
    PointSet p;
    p.dim = static_cast<int>(columns.size());
    std::size_t lineno = 1;
    while (lines.next(line)) {
        lineno = lines.number();
        if (line.empty()) continue;
        auto cells = split(line, ',');
        if (cells.size() != header.size())
            throw Error(at_line(name, lineno) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(header.size()));
        for (int c : columns) {
            double v = parse_number(cells[c], name, lineno);
            check_value(v, name, "line " + std::to_string(lineno));
            p.coords.push_back(v);
        }
        check_count(p.size(), name);
    }
    if (p.size() == 0) throw Error(name + ": no points");
    return p;
}

// The header of a .npy file: a Python dict literal such as
// {'descr': '<f8', 'fortran_order': False, 'shape': (1024, 2), }
struct NpyHeader {
    std::string descr;
    bool fortran_order = false;
    std::vector<std::uint64_t> shape;
};

class NpyHeaderParser {
  public:
    NpyHeaderParser(const std::string& text, const std::string& name) : t_(text), name_(name) {}

    NpyHeader parse() {
        NpyHeader h;
        bool descr = false, order = false, shape = false;
        expect('{');
        while (skip_space(), peek() != '}') {
            std::string key = quoted();
            expect(':');
            skip_space();
            if (key == "descr") {
                if (peek() == '[')
                    fail(
                        "structured dtypes (field lists) are not supported; save a plain (n, d) "
                        "array");
                h.descr = quoted();
                descr = true;
            } else if (key == "fortran_order") {
                h.fortran_order = boolean();
                order = true;
            } else if (key == "shape") {
                h.shape = tuple();
                shape = true;
            } else {
                fail("unknown header key '" + key + "'");
            }
            skip_space();
            if (peek() == ',')
                ++i_;
            else if (peek() != '}')
                fail("expected ',' or '}' in the header");
        }
        if (!descr || !order || !shape) fail("the header needs descr, fortran_order and shape");
        return h;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(name_ + ": bad .npy header: " + what);
    }
    char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
    void skip_space() {
        while (i_ < t_.size() &&
               (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r'))
            ++i_;
    }
    void expect(char c) {
        skip_space();
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    std::string quoted() {
        skip_space();
        const char q = peek();
        if (q != '\'' && q != '"') fail("expected a quoted string");
        const std::size_t end = t_.find(q, i_ + 1);
        if (end == std::string::npos) fail("unterminated string");
        std::string s = t_.substr(i_ + 1, end - i_ - 1);
        i_ = end + 1;
        return s;
    }
    bool boolean() {
        if (t_.compare(i_, 4, "True") == 0) {
            i_ += 4;
            return true;
        }
        if (t_.compare(i_, 5, "False") == 0) {
            i_ += 5;
            return false;
        }
        fail("fortran_order must be True or False");
    }
    std::vector<std::uint64_t> tuple() {
        std::vector<std::uint64_t> v;
        expect('(');
        while (skip_space(), peek() != ')') {
            if (!std::isdigit(static_cast<unsigned char>(peek())))
                fail("the shape must be a tuple of non-negative integers");
            std::uint64_t x = 0;
            while (std::isdigit(static_cast<unsigned char>(peek()))) {
                if (x > (std::uint64_t(1) << 40)) fail("a shape dimension is out of range");
                x = x * 10 + static_cast<std::uint64_t>(t_[i_++] - '0');
            }
            if (peek() == 'L') ++i_;  // Python 2 long
            v.push_back(x);
            if (v.size() > 32) fail("the shape has too many dimensions");
            skip_space();
            if (peek() == ',')
                ++i_;
            else if (peek() != ')')
                fail("expected ',' or ')' in the shape");
        }
        ++i_;
        return v;
    }

    const std::string& t_;
    const std::string& name_;
    std::size_t i_ = 0;
};

std::string shape_text(const std::vector<std::uint64_t>& shape) {
    std::string s = "(";
    for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

void read_exactly(std::istream& in, void* data, std::uint64_t bytes, const std::string& name) {
    if (!in.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes)))
        throw Error(name + ": truncated (the file ended early)");
}

PointSet read_npy(std::istream& in, std::uint64_t size, const std::string& name) {
    char magic[10];
    if (size < 10 || !in.read(magic, 10) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
        throw Error(name + ": not a .npy file");
    const int major = static_cast<unsigned char>(magic[6]);
    if (major < 1 || major > 3)
        throw Error(name + ": .npy format version " + std::to_string(major) +
                    " is not supported (1 to 3)");
    std::uint64_t hlen =
        static_cast<unsigned char>(magic[8]) | (static_cast<unsigned char>(magic[9]) << 8);
    std::uint64_t start = 10;
    if (major >= 2) {
        char more[2];
        if (size < 12 || !in.read(more, 2)) throw Error(name + ": truncated .npy header");
        hlen |= (std::uint64_t(static_cast<unsigned char>(more[0])) << 16) |
                (std::uint64_t(static_cast<unsigned char>(more[1])) << 24);
        start = 12;
    }
    if (hlen > kMaxNpyHeaderBytes)
        throw Error(name + ": .npy header of " + std::to_string(hlen) + " bytes; the limit is " +
                    std::to_string(kMaxNpyHeaderBytes));
    if (hlen > size - start)
        throw Error(name + ": truncated .npy header (" + std::to_string(hlen) +
                    " bytes announced, " + std::to_string(size - start) + " in the file)");
    std::string text(hlen, ' ');
    read_exactly(in, &text[0], hlen, name);
    const NpyHeader h = NpyHeaderParser(text, name).parse();
    const bool f8 = h.descr == "<f8", f4 = h.descr == "<f4";
    if (!f8 && !f4)
        throw Error(name + ": dtype '" + printable(h.descr, 41) +
                    "' is not supported (little-endian float64 '<f8' or float32 '<f4')");
    if (h.fortran_order) throw Error(name + ": Fortran-ordered arrays are not supported");
    if (h.shape.size() != 2 || h.shape[0] == 0 || h.shape[1] == 0)
        throw Error(name + ": shape " + shape_text(h.shape) +
                    ", expected a 2D array (n, d) with n, d >= 1");
    const std::uint64_t n = h.shape[0], d = h.shape[1];
    check_dimension(d, name);
    check_count(n, name);
    // the shape is checked against the file's size before anything is allocated for it
    const std::uint64_t item = f8 ? 8 : 4, data = size - start - hlen, need = n * d * item;
    if (data != need)
        throw Error(name + ": shape " + shape_text(h.shape) + " needs " + std::to_string(need) +
                    " bytes of " + (f8 ? "float64" : "float32") + " data, the file has " +
                    std::to_string(data));
    PointSet p(n, static_cast<int>(d));
    if (f8) {
        read_exactly(in, p.coords.data(), need, name);
    } else {
        std::vector<float> tmp(p.coords.size());
        read_exactly(in, tmp.data(), need, name);
        for (std::size_t i = 0; i < tmp.size(); ++i) p.coords[i] = tmp[i];
    }
    for (std::size_t i = 0; i < p.coords.size(); ++i)
        check_value(p.coords[i], name, "point " + std::to_string(i / p.dim));
    return p;
}

PointSet read_bin(std::istream& in, std::uint64_t size, const std::string& name, int dim) {
    if (dim <= 0) throw Error(name + ": .bin files carry no dimension; give the scene");
    const std::uint64_t row = sizeof(double) * static_cast<std::uint64_t>(dim);
    if (size == 0 || size % row != 0)
        throw Error(name + ": size " + std::to_string(size) + " is not a multiple of " +
                    std::to_string(row) + " bytes (" + std::to_string(dim) + " float64 per point)");
    check_count(size / row, name);
    PointSet p(size / row, dim);
    read_exactly(in, p.coords.data(), size, name);
    for (std::size_t i = 0; i < p.coords.size(); ++i)
        check_value(p.coords[i], name, "point " + std::to_string(i / dim));
    return p;
}

}  // namespace

PointFormat point_format_from_path(const std::string& path) {
    std::string e = extension(path);
    if (e == "txt" || e == "dat") return PointFormat::Text;
    if (e == "csv") return PointFormat::Csv;
    if (e == "npy") return PointFormat::Npy;
    if (e == "bin") return PointFormat::Bin;
    throw Error(path + ": unknown point file extension '" + e +
                "' (known: .txt, .csv, .npy, .bin)");
}

void write_points_to(std::ostream& out, PointFormat format, const PointSet& points,
                     const Scene& scene) {
    switch (format) {
    case PointFormat::Text: write_text(out, points); break;
    case PointFormat::Csv: write_csv(out, points, scene); break;
    case PointFormat::Npy: write_npy(out, points); break;
    case PointFormat::Bin:
        out.write(reinterpret_cast<const char*>(points.coords.data()),
                  static_cast<std::streamsize>(points.coords.size() * sizeof(double)));
        break;
    }
}

void write_points(const std::string& path, const PointSet& points, const Scene& scene) {
    const PointFormat f = point_format_from_path(path);
    write_file_atomically(
        path, [&](std::ostream& out) { write_points_to(out, f, points, scene); },
        f == PointFormat::Npy || f == PointFormat::Bin);
}

PointSet read_points_from(std::istream& in, std::uint64_t size, PointFormat format,
                          const std::string& name, int dim) {
    PointSet p;
    switch (format) {
    case PointFormat::Text: p = read_text(in, name); break;
    case PointFormat::Csv: p = read_csv(in, name); break;
    case PointFormat::Npy: p = read_npy(in, size, name); break;
    case PointFormat::Bin: p = read_bin(in, size, name, dim); break;
    }
    if (dim > 0 && p.dim != dim)
        throw Error(name + ": points have dimension " + std::to_string(p.dim) + ", the scene has " +
                    std::to_string(dim));
    return p;
}

PointSet read_points(const std::string& path, int dim) {
    if (extension(path) == "tile") {  // an error tile's raw binary (core/tile_export.h)
        PointSet p = read_tile_binary(path).points;
        if (dim > 0 && p.dim != dim)
            throw Error(path + ": the tile has dimension " + std::to_string(p.dim) +
                        ", the scene has " + std::to_string(dim));
        return p;
    }
    const PointFormat format = point_format_from_path(path);
    const std::uint64_t size = readable_file_size(path, "point file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read point file '" + path + "'");
    return read_points_from(in, size, format, path, dim);
}

}  // namespace fsot
