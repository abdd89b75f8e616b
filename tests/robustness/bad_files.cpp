#include "tests/robustness/bad_files.h"

#include "formats/image/image_writers.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace heliograph::robustness {

namespace fs = std::filesystem;

void writePrefix(const fs::path& from, const fs::path& to, std::size_t count) {
    std::string b = readBytes(from);
    writeBytes(to, b.substr(0, std::min(count, b.size())));
}

std::string hdrHeader(long long width, long long height) {
    return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
}

std::string hdrImage(int width, int height) {
    std::string s = hdrHeader(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            // Mantissas 64..191 with exponent 128 (values 0.25..0.75): never the 2,2 RLE marker.
            s += static_cast<char>(64 + (x * 127) / std::max(1, width - 1));
            s += static_cast<char>(64 + (y * 127) / std::max(1, height - 1));
            s += static_cast<char>(128);
            s += static_cast<char>(128);
        }
    return s;
}

void writeExrImage(const fs::path& path, int width, int height) {
    image::FloatImage im;
    im.width = width;
    im.height = height;
    im.channels = 3;
    im.pixels.resize(static_cast<std::size_t>(width) * height * 3);
    for (std::size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = 0.1f + 0.001f * static_cast<float>(i % 997);
    image::writeExr(path, im);
}

bool setExrBox(std::string& exr, const std::string& name, int xMin, int yMin, int xMax, int yMax) {
    const std::string key = name + std::string(1, '\0') + "box2i" + std::string(1, '\0');
    auto at = exr.find(key);
    if (at == std::string::npos) return false;
    std::size_t value = at + key.size() + 4;  // after the 4-byte attribute size
    if (value + 16 > exr.size()) return false;
    int box[4] = {xMin, yMin, xMax, yMax};
    std::memcpy(exr.data() + value, box, sizeof box);  // OpenEXR is little-endian, as is x86
    return true;
}

std::size_t exrHeaderEnd(const std::string& exr) {
    std::size_t p = 8;
    while (p < exr.size()) {
        if (exr[p] == '\0') return p + 1;
        std::size_t name = exr.find('\0', p);
        if (name == std::string::npos) return 0;
        std::size_t type = exr.find('\0', name + 1);
        if (type == std::string::npos || type + 5 > exr.size()) return 0;
        std::uint32_t size;
        std::memcpy(&size, exr.data() + type + 1, 4);
        p = type + 5 + size;
    }
    return 0;
}

bool growExrWindow(std::string& exr, int width, int height) {
    const std::size_t table = exrHeaderEnd(exr);
    if (!table) return false;
    // ZIP compression stores 16 scanlines per chunk; count the chunks the file has now.
    std::uint64_t first;
    std::memcpy(&first, exr.data() + table, 8);
    const std::size_t oldChunks = (first - table) / 8;
    const std::size_t newChunks = (static_cast<std::size_t>(height) + 15) / 16;
    if (!setExrBox(exr, "dataWindow", 0, 0, width - 1, height - 1)) return false;
    const std::uint64_t shift = (newChunks - oldChunks) * 8;
    std::string offsets;
    for (std::size_t i = 0; i < newChunks; ++i) {
        std::uint64_t o;
        std::memcpy(&o, exr.data() + table + 8 * (i < oldChunks ? i : 0), 8);
        o += shift;
        offsets.append(reinterpret_cast<const char*>(&o), 8);
    }
    exr.replace(table, oldChunks * 8, offsets);
    return true;
}

namespace {
void put32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
}  // namespace

std::string Glb::bytes() const {
    std::string j = json;
    while (j.size() % 4) j += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::size_t total = 12 + 8 + j.size() + (bin.empty() ? 0 : 8 + b.size());
    std::string s;
    put32(s, magic);
    put32(s, version);
    put32(s, static_cast<std::uint32_t>(totalLength >= 0 ? totalLength : static_cast<long long>(total)));
    put32(s, static_cast<std::uint32_t>(jsonLength >= 0 ? jsonLength : static_cast<long long>(j.size())));
    put32(s, jsonType);
    s += j;
    if (!bin.empty()) {
        put32(s, static_cast<std::uint32_t>(binLength >= 0 ? binLength : static_cast<long long>(b.size())));
        put32(s, binType);
        s += b;
    }
    return s;
}

Glb triangleGlb(const std::vector<float>& points, const std::vector<std::uint16_t>& indices, int accessorCountBoost) {
    Glb g;
    std::string pos(reinterpret_cast<const char*>(points.data()), points.size() * sizeof(float));
    std::string idx(reinterpret_cast<const char*>(indices.data()), indices.size() * sizeof(std::uint16_t));
    while (idx.size() % 4) idx += '\0';
    g.bin = pos + idx;
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i + 2 < points.size(); i += 3)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::fmin(lo[c], points[i + c]);
            hi[c] = std::fmax(hi[c], points[i + c]);
        }
    auto num = [](float v) { return std::isfinite(v) ? std::to_string(v) : std::string("0"); };
    const std::size_t vertices = points.size() / 3;
    g.json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
             R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
             R"("buffers":[{"byteLength":)" + std::to_string(g.bin.size()) + R"(}],)"
             R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(pos.size()) +
             R"(},{"buffer":0,"byteOffset":)" + std::to_string(pos.size()) + R"(,"byteLength":)" +
             std::to_string(indices.size() * 2) + R"(}],)"
             R"("accessors":[{"bufferView":0,"componentType":5126,"type":"VEC3","count":)" +
             std::to_string(vertices + accessorCountBoost) + R"(,"min":[)" + num(lo[0]) + "," + num(lo[1]) + "," +
             num(lo[2]) + R"(],"max":[)" + num(hi[0]) + "," + num(hi[1]) + "," + num(hi[2]) + R"(]},)"
             R"({"bufferView":1,"componentType":5123,"type":"SCALAR","count":)" + std::to_string(indices.size()) +
             R"(}]})";
    return g;
}

std::string usda(const std::string& body) { return "#usda 1.0\n" + body; }

std::string usdaMesh(const std::string& points, const std::string& counts, const std::string& indices,
                     const std::string& extra) {
    return usda("def Mesh \"M\" {\n    point3f[] points = " + points + "\n    int[] faceVertexCounts = " + counts +
                "\n    int[] faceVertexIndices = " + indices + "\n    uniform token subdivisionScheme = \"none\"\n" +
                extra + "}\n");
}

std::string usdzArchive(const std::vector<std::pair<std::string, std::string>>& members) {
    auto le16 = [](std::string& s, unsigned v) {
        s += static_cast<char>(v & 0xff);
        s += static_cast<char>((v >> 8) & 0xff);
    };
    auto le32 = [&](std::string& s, std::uint32_t v) {
        le16(s, v & 0xffff);
        le16(s, v >> 16);
    };
    std::string out, central;
    for (const auto& [name, data] : members) {
        const std::uint32_t local = static_cast<std::uint32_t>(out.size());
        // Pad with an extra field so the data starts on a 64-byte boundary.
        std::size_t dataStart = local + 30 + name.size();
        unsigned pad = static_cast<unsigned>((64 - dataStart % 64) % 64);
        if (pad && pad < 4) pad += 64;
        le32(out, 0x04034b50);
        le16(out, 20), le16(out, 0), le16(out, 0), le16(out, 0), le16(out, 0);
        le32(out, 0);  // crc (not checked by readers of stored USDZ members we test)
        le32(out, static_cast<std::uint32_t>(data.size()));
        le32(out, static_cast<std::uint32_t>(data.size()));
        le16(out, static_cast<unsigned>(name.size()));
        le16(out, pad);
        out += name;
        if (pad) {
            le16(out, 0x1986), le16(out, pad - 4);
            out += std::string(pad - 4, '\0');
        }
        out += data;
        le32(central, 0x02014b50);
        le16(central, 20), le16(central, 20), le16(central, 0), le16(central, 0), le16(central, 0), le16(central, 0);
        le32(central, 0);
        le32(central, static_cast<std::uint32_t>(data.size()));
        le32(central, static_cast<std::uint32_t>(data.size()));
        le16(central, static_cast<unsigned>(name.size()));
        le16(central, 0), le16(central, 0), le16(central, 0), le16(central, 0);
        le32(central, 0);
        le32(central, local);
        central += name;
    }
    const std::uint32_t cdOffset = static_cast<std::uint32_t>(out.size());
    out += central;
    le32(out, 0x06054b50);
    le16(out, 0), le16(out, 0);
    le16(out, static_cast<unsigned>(members.size())), le16(out, static_cast<unsigned>(members.size()));
    le32(out, static_cast<std::uint32_t>(central.size()));
    le32(out, cdOffset);
    le16(out, 0);
    return out;
}

}  // namespace heliograph::robustness
