#include "core/point_io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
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

void write_csv(std::ostream& out, const PointSet& p, const Scene& scene) {
    const bool pixel = scene.points.coordinate == ClassCoordinate::Pixel;
    out << (pixel ? "index,pixel_x,pixel_y,sample" : "index,c");
    for (int k = 0; k < p.dim; ++k) out << ',' << coordinate_name(k);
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
        out << '\n';
    }
}

void write_npy(std::ostream& out, const PointSet& p) {
    std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(p.size()) +
                         ", " + std::to_string(p.dim) + "), }";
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

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream s(line);
    while (std::getline(s, cur, sep)) out.push_back(cur);
    return out;
}

double parse_number(const std::string& token, const std::string& path, std::size_t line) {
    const char* s = token.c_str();
    char* end = nullptr;
    double v = std::strtod(s, &end);
    while (end && (*end == ' ' || *end == '\r' || *end == '\t')) ++end;
    if (end == s || (end && *end != '\0'))
        throw Error(path + ":" + std::to_string(line) + ": '" + token + "' is not a number");
    return v;
}

PointSet read_text(std::istream& in, const std::string& path) {
    PointSet p;
    p.dim = 0;
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::istringstream s(line);
        std::string tok;
        int count = 0;
        while (s >> tok) {
            double v = parse_number(tok, path, lineno);
            check_value(v, path, "line " + std::to_string(lineno));
            p.coords.push_back(v);
            ++count;
        }
        if (p.dim == 0) p.dim = count;
        else if (count != p.dim)
            throw Error(path + ":" + std::to_string(lineno) + ": " + std::to_string(count) +
                        " coordinates, expected " + std::to_string(p.dim));
    }
    if (p.dim == 0) throw Error(path + ": no points");
    return p;
}

PointSet read_csv(std::istream& in, const std::string& path) {
    std::string line;
    if (!std::getline(in, line)) throw Error(path + ": empty file");
    auto header = split(line, ',');
    std::vector<int> columns;
    for (std::size_t c = 0; c < header.size(); ++c) {
        std::string h = header[c];
        while (!h.empty() && (h.back() == '\r' || h.back() == ' ')) h.pop_back();
        if (h == coordinate_name(static_cast<int>(columns.size()))) columns.push_back(static_cast<int>(c));
    }
    if (columns.empty()) throw Error(path + ":1: no coordinate columns (expected x, y, ...)");
    PointSet p;
    p.dim = static_cast<int>(columns.size());
    std::size_t lineno = 1;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.empty() || line == "\r") continue;
        auto cells = split(line, ',');
        if (cells.size() != header.size())
            throw Error(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(header.size()));
        for (int c : columns) {
            double v = parse_number(cells[c], path, lineno);
            check_value(v, path, "line " + std::to_string(lineno));
            p.coords.push_back(v);
        }
    }
    if (p.size() == 0) throw Error(path + ": no points");
    return p;
}

PointSet read_npy(std::istream& in, const std::string& path) {
    char magic[10];
    if (!in.read(magic, 10) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
        throw Error(path + ": not a .npy file");
    std::size_t hlen;
    if (magic[6] == 1) {
        hlen = static_cast<unsigned char>(magic[8]) | (static_cast<unsigned char>(magic[9]) << 8);
    } else {
        char more[2];
        if (!in.read(more, 2)) throw Error(path + ": truncated header");
        hlen = static_cast<unsigned char>(magic[8]) | (static_cast<unsigned char>(magic[9]) << 8) |
               (static_cast<unsigned char>(more[0]) << 16) | (static_cast<std::size_t>(static_cast<unsigned char>(more[1])) << 24);
    }
    std::string header(hlen, ' ');
    if (!in.read(&header[0], static_cast<std::streamsize>(hlen))) throw Error(path + ": truncated header");
    bool f8 = header.find("'<f8'") != std::string::npos, f4 = header.find("'<f4'") != std::string::npos;
    if (!f8 && !f4) throw Error(path + ": only little-endian float64/float32 arrays are supported");
    if (header.find("'fortran_order': False") == std::string::npos)
        throw Error(path + ": Fortran-ordered arrays are not supported");
    auto open = header.find('('), close = header.find(')');
    if (open == std::string::npos || close == std::string::npos) throw Error(path + ": no shape in header");
    std::vector<std::size_t> shape;
    for (auto& tok : split(header.substr(open + 1, close - open - 1), ','))
        if (tok.find_first_of("0123456789") != std::string::npos) shape.push_back(std::stoull(tok));
    if (shape.size() != 2) throw Error(path + ": expected a 2D array of shape (n, d)");
    PointSet p(shape[0], static_cast<int>(shape[1]));
    if (f8) {
        if (!in.read(reinterpret_cast<char*>(p.coords.data()), static_cast<std::streamsize>(p.coords.size() * 8)))
            throw Error(path + ": truncated data");
    } else {
        std::vector<float> tmp(p.coords.size());
        if (!in.read(reinterpret_cast<char*>(tmp.data()), static_cast<std::streamsize>(tmp.size() * 4)))
            throw Error(path + ": truncated data");
        for (std::size_t i = 0; i < tmp.size(); ++i) p.coords[i] = tmp[i];
    }
    for (std::size_t i = 0; i < p.coords.size(); ++i) check_value(p.coords[i], path, "point " + std::to_string(i / p.dim));
    return p;
}

PointSet read_bin(std::istream& in, const std::string& path, int dim) {
    if (dim <= 0) throw Error(path + ": .bin files carry no dimension; give the scene");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t row = sizeof(double) * dim;
    if (bytes.empty() || bytes.size() % row != 0)
        throw Error(path + ": size " + std::to_string(bytes.size()) + " is not a multiple of " +
                    std::to_string(row) + " bytes (" + std::to_string(dim) + " float64 per point)");
    PointSet p(bytes.size() / row, dim);
    std::memcpy(p.coords.data(), bytes.data(), bytes.size());
    for (std::size_t i = 0; i < p.coords.size(); ++i) check_value(p.coords[i], path, "point " + std::to_string(i / dim));
    return p;
}

}  // namespace

PointFormat point_format_from_path(const std::string& path) {
    std::string e = extension(path);
    if (e == "txt" || e == "dat") return PointFormat::Text;
    if (e == "csv") return PointFormat::Csv;
    if (e == "npy") return PointFormat::Npy;
    if (e == "bin") return PointFormat::Bin;
    throw Error(path + ": unknown point file extension '" + e + "' (known: .txt, .csv, .npy, .bin)");
}

void write_points(const std::string& path, const PointSet& points, const Scene& scene) {
    PointFormat f = point_format_from_path(path);
    bool binary = f == PointFormat::Npy || f == PointFormat::Bin;
    write_file_atomically(path, [&](std::ostream& out) {
        switch (f) {
        case PointFormat::Text: write_text(out, points); break;
        case PointFormat::Csv: write_csv(out, points, scene); break;
        case PointFormat::Npy: write_npy(out, points); break;
        case PointFormat::Bin:
            out.write(reinterpret_cast<const char*>(points.coords.data()),
                      static_cast<std::streamsize>(points.coords.size() * sizeof(double)));
            break;
        }
    }, binary);
}

PointSet read_points(const std::string& path, int dim) {
    if (extension(path) == "tile") {  // an error tile's raw binary (core/tile_export.h)
        PointSet p = read_tile_binary(path).points;
        if (dim > 0 && p.dim != dim)
            throw Error(path + ": the tile has dimension " + std::to_string(p.dim) + ", the scene has " +
                        std::to_string(dim));
        return p;
    }
    PointFormat f = point_format_from_path(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read point file '" + path + "'");
    PointSet p;
    switch (f) {
    case PointFormat::Text: p = read_text(in, path); break;
    case PointFormat::Csv: p = read_csv(in, path); break;
    case PointFormat::Npy: p = read_npy(in, path); break;
    case PointFormat::Bin: p = read_bin(in, path, dim); break;
    }
    if (dim > 0 && p.dim != dim)
        throw Error(path + ": points have dimension " + std::to_string(p.dim) + ", the scene has " + std::to_string(dim));
    return p;
}

}  // namespace fsot
