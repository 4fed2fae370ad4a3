#include "orienteer/mapmakers/io/map_file.hpp"

#include "orienteer/mapmakers/io/cell_tree_file.hpp"
#include "orienteer/mapmakers/periodic.hpp"

#include "orienteer/mapmakers/precise/precise_map.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace orienteer::mapmakers {

namespace {

const std::string kMagic = "orienteer-map";

std::string hex16(std::uint64_t v) {
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << v;
    return s.str();
}

std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw MapFileError(path + ": " + what);
}

const char* typeName(DofType t) {
    return t == DofType::Translate ? "translate" : t == DofType::Rotate ? "rotate" : "parameter";
}

std::string serialiseHeader(const MapFileHeader& h, std::uint64_t payloadBytes,
                            std::uint64_t checksum) {
    std::ostringstream s;
    s << kMagic << ' ' << kMapFormatVersion << '\n'; // what follows is this version's form
    s << "scene-hash " << h.sceneHash << '\n';
    s << "method " << h.method << '\n';
    for (const auto& [k, v] : h.parameters) {
        if (k.find_first_of("=\n ") != std::string::npos || v.find('\n') != std::string::npos)
            throw MapFileError("map parameter '" + k + "' contains a space, '=' or newline");
        s << "param " << k << '=' << v << '\n';
    }
    for (const Dof& d : h.dofs) {
        s << "dof " << d.fullName << ' ' << typeName(d.type) << ' ' << axisName(d.axis) << ' '
          << num(d.lo) << ' ' << num(d.hi);
        // Version 2: every rotate DOF says whether it wraps (docs/maps.md "Map files").
        if (d.type == DofType::Rotate) s << (wraps(d) ? " periodic" : " bounded");
        s << '\n';
    }
    s << "payload " << payloadBytes << ' ' << hex16(checksum) << '\n';
    return s.str();
}

double parseDouble(const std::string& path, int line, const std::string& text) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size()) return v;
    } catch (const std::exception&) {
    }
    fail(path, "line " + std::to_string(line) + ": expected a number, found '" + text + "'");
}

// Parses the header; `rest` receives the bytes after it.
MapFileContents parse(const std::string& path, const std::string& bytes, bool wantPayload) {
    MapFileContents c;
    std::size_t pos = 0;
    int lineNo = 0;
    auto nextLine = [&](std::string& line) {
        const std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos) return false;
        line = bytes.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        return true;
    };
    std::string line;
    if (bytes.compare(0, kMagic.size() + 1, kMagic + " ") != 0)
        fail(path, "not an Orienteer map file (expected it to start with '" + kMagic + "')");
    if (!nextLine(line)) fail(path, "truncated map file: the header ends early (line 1)");
    {
        const std::string v = line.substr(kMagic.size() + 1);
        char* end = nullptr;
        const long version = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || version < 1)
            fail(path, "line 1: expected a format version number, found '" + v + "'");
        if (version > kMapFormatVersion)
            fail(path, "map format version " + std::to_string(version) +
                           " is newer than this program reads (version " +
                           std::to_string(kMapFormatVersion) + "); use a newer Orienteer");
        c.header.version = static_cast<int>(version);
    }
    bool sawPayload = false, sawHash = false, sawMethod = false;
    std::size_t payloadSize = 0;
    std::string checksum;
    while (!sawPayload) {
        if (!nextLine(line))
            fail(path, "truncated map file: the header ends early (after line " +
                           std::to_string(lineNo) + ")");
        std::istringstream in(line);
        std::string key;
        in >> key;
        auto where = [&] { return "line " + std::to_string(lineNo) + ": "; };
        if (key == "scene-hash") {
            in >> c.header.sceneHash;
            sawHash = true;
        } else if (key == "method") {
            in >> c.header.method;
            sawMethod = !c.header.method.empty();
        } else if (key == "param") {
            std::string kv = line.substr(6);
            const auto eq = kv.find('=');
            if (eq == std::string::npos) fail(path, where() + "expected 'param KEY=VALUE'");
            c.header.parameters.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
        } else if (key == "dof") {
            std::string name, type, axis, lo, hi, wrap, extra;
            in >> name >> type >> axis >> lo >> hi >> wrap;
            if (hi.empty() || (in >> extra))
                fail(path, where() + "expected 'dof NAME translate|rotate|parameter x|y|z LO HI "
                                     "[periodic|bounded]'");
            Dof d;
            d.fullName = name;
            d.name = name.substr(name.rfind('.') == std::string::npos ? 0 : name.rfind('.') + 1);
            if (type == "translate")
                d.type = DofType::Translate;
            else if (type == "rotate")
                d.type = DofType::Rotate;
            else if (type == "parameter") // a design parameter (docs/maps.md "Map files")
                d.type = DofType::Parameter;
            else
                fail(path, where() + "expected DOF type translate, rotate or parameter, found '" +
                               type + "'");
            if (axis == "x")
                d.axis = Axis::X;
            else if (axis == "y")
                d.axis = Axis::Y;
            else if (axis == "z")
                d.axis = Axis::Z;
            else
                fail(path, where() + "expected DOF axis x, y or z, found '" + axis + "'");
            d.lo = parseDouble(path, lineNo, lo);
            d.hi = parseDouble(path, lineNo, hi);
            if (!(d.lo <= d.hi)) fail(path, where() + "DOF range lo > hi");
            // docs/maps.md: a line without the word (format version 1) takes the scene files'
            // default rule, a rotation spanning a full turn wraps.
            const bool fullTurn = spansFullTurn(d.type, d.lo, d.hi);
            if (wrap.empty())
                d.periodic = fullTurn;
            else if (wrap == "bounded")
                d.periodic = false;
            else if (wrap != "periodic")
                fail(path, where() +
                               "expected 'periodic' or 'bounded' after the DOF range, found '" +
                               wrap + "'");
            else if (!fullTurn)
                fail(path, where() + "DOF " + name +
                               " is marked periodic but is not a rotation spanning a full turn");
            else
                d.periodic = true;
            c.header.dofs.push_back(d);
        } else if (key == "payload") {
            std::string size;
            in >> size >> checksum;
            char* end = nullptr;
            payloadSize = std::strtoull(size.c_str(), &end, 10);
            if (size.empty() || *end != '\0' || checksum.size() != 16)
                fail(path, where() + "expected 'payload BYTES CHECKSUM'");
            sawPayload = true;
        } else {
            fail(path, where() + "unknown header entry '" + key + "'");
        }
    }
    if (!sawHash || !sawMethod) fail(path, "map header lacks its scene-hash or method line");
    const std::size_t available = bytes.size() - pos;
    if (available < payloadSize)
        fail(path, "truncated map file: payload has " + std::to_string(available) + " of " +
                       std::to_string(payloadSize) + " bytes");
    if (available > payloadSize)
        fail(path, "corrupt map file: " + std::to_string(available - payloadSize) +
                       " unexpected bytes after the payload");
    (void)wantPayload;
    {
        c.payload = bytes.substr(pos, payloadSize);
        if (hex16(fnv1a64(c.payload)) != checksum)
            fail(path, "corrupt map file: payload checksum " + hex16(fnv1a64(c.payload)) +
                           " differs from the recorded " + checksum);
    }
    return c;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, std::string("cannot open map file: ") + std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

std::optional<std::string> MapFileHeader::parameter(const std::string& key) const {
    for (const auto& [k, v] : parameters)
        if (k == key) return v;
    return std::nullopt;
}

std::uint64_t fnv1a64(const std::string& bytes) {
    return fnv1a64(bytes.data(), bytes.size());
}

std::uint64_t fnv1a64(const char* bytes, std::size_t n, std::uint64_t h) {
    for (std::size_t i = 0; i < n; ++i) {
        h ^= static_cast<unsigned char>(bytes[i]);
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::string mapFileHeaderText(const MapFileHeader& header, std::uint64_t payloadBytes,
                              std::uint64_t payloadChecksum) {
    return serialiseHeader(header, payloadBytes, payloadChecksum);
}

void writeMapFile(const std::string& path, const MapFileHeader& header,
                  const std::string& payload) {
    const std::string bytes = serialiseHeader(header, payload.size(), fnv1a64(payload)) + payload;
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    std::string tmpl = dir + "/." + base + ".tmp-XXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
        fail(path,
             std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
    const std::string tmp(name.data());
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string err = std::strerror(errno);
            ::close(fd);
            ::unlink(tmp.c_str());
            fail(path, "cannot write map file: " + err);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
        const std::string err = std::strerror(errno);
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(path, "cannot flush map file: " + err);
    }
    ::close(fd);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmp.c_str());
        fail(path, "cannot move the finished map into place: " + err);
    }
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

MapFileContents readMapFile(const std::string& path,
                            const std::optional<std::string>& expectedSceneHash) {
    MapFileContents c = parse(path, readAll(path), true);
    if (expectedSceneHash && c.header.sceneHash != *expectedSceneHash)
        fail(path, "this map was made for another scene (scene hash " + c.header.sceneHash +
                       ", the scene given has " + *expectedSceneHash +
                       "); remake it with `cspace map`");
    return c;
}

MapFileHeader readMapHeader(const std::string& path) {
    return parse(path, readAll(path), false).header;
}

std::unique_ptr<CSpaceMap> loadMap(const std::string& path,
                                   const std::optional<std::string>& expectedSceneHash) {
    return mapFromContents(readMapFile(path, expectedSceneHash), path);
}

std::unique_ptr<CSpaceMap> loadMapFromBytes(const std::string& bytes, const std::string& name) {
    return mapFromContents(parse(name, bytes, true), name);
}

std::unique_ptr<CSpaceMap> mapFromContents(const MapFileContents& c, const std::string& path) {
    if (c.header.method == "analytic")
        return std::make_unique<PreciseMap>(PreciseMap::fromContents(c, path));
    if (isOmnimodelMethod(c.header.method)) return cellTreeFromContents(c, path);
    fail(path, "maps of method '" + c.header.method + "' cannot be loaded by this build");
}

void copyMapWithParameters(const std::string& from, const std::string& to,
                           const std::vector<std::pair<std::string, std::string>>& extra) {
    MapFileContents c = readMapFile(from);
    for (const auto& kv : extra) { // a key already there takes the new value, once
        auto it = std::find_if(c.header.parameters.begin(), c.header.parameters.end(),
                               [&](const auto& p) { return p.first == kv.first; });
        if (it == c.header.parameters.end())
            c.header.parameters.push_back(kv);
        else
            it->second = kv.second;
    }
    writeMapFile(to, c.header, c.payload);
    std::remove(from.c_str());
}

std::vector<std::string> describeMap(const std::string& path) {
    const MapFileContents c = readMapFile(path);
    std::vector<std::string> lines;
    lines.push_back("map: " + path);
    lines.push_back("format version: " + std::to_string(c.header.version));
    lines.push_back("method: " + c.header.method);
    // docs/maps.md: the two kinds of map mean different things by contact.
    if (c.header.method == "analytic")
        lines.push_back("contact means: on the C-space obstacle's surface, within the tolerance");
    else if (isOmnimodelMethod(c.header.method))
        lines.push_back("contact means: an undecided cell (may hold safe and prohibited "
                        "configurations)");
    lines.push_back("scene hash: " + c.header.sceneHash);
    lines.push_back("dimension: " + std::to_string(c.header.dofs.size()));
    for (const Dof& d : c.header.dofs)
        lines.push_back("dof: " + d.fullName + " " + typeName(d.type) + " " + axisName(d.axis) +
                        " [" + num(d.lo) + ", " + num(d.hi) + "]" + (wraps(d) ? " periodic" : ""));
    if (c.header.method == "analytic")
        lines.push_back(c.header.parameter("geometry") == "conservative"
                            ? "geometry: conservative, not precise (convex hulls replaced mesh "
                              "components: safe answers hold, prohibited ones may not)"
                            : "geometry: precise");
    for (const auto& [k, v] : c.header.parameters)
        if (k != "geometry") lines.push_back(k + ": " + v);
    if (c.header.method == "analytic") {
        const PreciseMap m = PreciseMap::fromContents(c, path);
        lines.push_back("set-tree nodes: " + std::to_string(m.obstacle().nodeCount()));
        lines.push_back("flats: " + std::to_string(m.obstacle().flatCount()));
        lines.push_back("tape clauses: " + m.stats().entries.at("tape clauses"));
    } else if (isOmnimodelMethod(c.header.method)) {
        for (auto& line : describeCellTree(*cellTreeFromContents(c, path)))
            lines.push_back(std::move(line));
    }
    lines.push_back("payload bytes: " + std::to_string(c.payload.size()));
    return lines;
}

} // namespace orienteer::mapmakers
