// Writes the showroom's generated inputs: the sphere grid, the seed's gold and plastic spheres,
// a creased subdivision cage, a glTF model with an embedded base64 buffer, and a procedural
// studio HDR (Radiance RGBE). The outputs are committed under examples/showroom/; the
// showroom_generated test runs this program and checks that they are still what it writes.
//
//   make_showroom OUTDIR
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

void writeText(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::string previewMaterial(const std::string& name, double r, double g, double b, double metallic, double roughness) {
    std::string path = "</World/Looks/" + name;
    return "        def Material \"" + name + "\"\n        {\n"
           "            token outputs:surface.connect = " + path + "/Surface.outputs:surface>\n"
           "            def Shader \"Surface\"\n            {\n"
           "                uniform token info:id = \"UsdPreviewSurface\"\n"
           "                color3f inputs:diffuseColor = (" + num(r) + ", " + num(g) + ", " + num(b) + ")\n"
           "                float inputs:metallic = " + num(metallic) + "\n"
           "                float inputs:roughness = " + num(roughness) + "\n"
           "                token outputs:surface\n            }\n        }\n";
}

std::string sphere(const std::string& name, const std::string& material, double x, double y, double z, double radius) {
    return "    def Sphere \"" + name + "\" (\n        prepend apiSchemas = [\"MaterialBindingAPI\"]\n    )\n    {\n"
           "        rel material:binding = </World/Looks/" + material + ">\n"
           "        double radius = " + num(radius) + "\n"
           "        double3 xformOp:translate = (" + num(x) + ", " + num(y) + ", " + num(z) + ")\n"
           "        uniform token[] xformOpOrder = [\"xformOp:translate\"]\n    }\n";
}

const char* kHeader = "#usda 1.0\n(\n    defaultPrim = \"World\"\n    metersPerUnit = 1\n    upAxis = \"Y\"\n";

// Metallic down the rows (0 .. 1), roughness across (0.05 .. 1); the base colour goes from the
// seed's red plastic (metallic 0) to its gold (1.0, 0.766, 0.336) (metallic 1).
std::string spheresUsda() {
    const int n = 5;
    std::string looks, prims;
    for (int row = 0; row < n; ++row) {
        double metallic = row / double(n - 1);
        for (int col = 0; col < n; ++col) {
            double roughness = 0.05 + 0.95 * col / double(n - 1);
            double r = 0.8 + (1.0 - 0.8) * metallic, g = 0.05 + (0.766 - 0.05) * metallic,
                   b = 0.05 + (0.336 - 0.05) * metallic;
            std::string name = "M" + std::to_string(row) + "R" + std::to_string(col);
            looks += previewMaterial(name, r, g, b, metallic, roughness);
            prims += sphere("Sphere_" + name, name, (col - 2) * 1.1, (2 - row) * 1.1, 0.0, 0.5);
        }
    }
    return std::string(kHeader) + ")\n\ndef Xform \"World\"\n{\n    def Scope \"Looks\"\n    {\n" + looks + "    }\n\n" +
           prims + "}\n";
}

// The seed's two spheres; the DomeLight comes from a lighting sublayer (not a scene of its own).
std::string seedSpheresUsda() {
    return std::string(kHeader) + "    subLayers = [\n        @./lighting/studio_dome.usda@\n    ]\n)\n\n"
           "def Xform \"World\"\n{\n    def Scope \"Looks\"\n    {\n" +
           previewMaterial("Gold", 1.0, 0.766, 0.336, 1.0, 0.25) + previewMaterial("RedPlastic", 0.8, 0.05, 0.05, 0.0, 0.35) +
           "    }\n\n" + sphere("GoldSphere", "Gold", -0.6, 0.0, 0.0, 0.5) +
           sphere("PlasticSphere", "RedPlastic", 0.6, 0.0, 0.0, 0.5) + "}\n";
}

std::string studioDomeUsda() {
    return "#usda 1.0\n(\n    upAxis = \"Y\"\n)\n\n"
           "def Xform \"World\"\n{\n    def DomeLight \"Studio\"\n    {\n"
           "        float inputs:intensity = 1\n"
           "        asset inputs:texture:file = @../studio.hdr@\n"
           "        token inputs:texture:format = \"latlong\"\n    }\n}\n";
}

// A unit cube whose four top edges are sharp creases and whose vertical edges are half sharp.
std::string creasedCageUsda() {
    return "#usda 1.0\n(\n    defaultPrim = \"Cage\"\n    upAxis = \"Y\"\n)\n\n"
           "def Mesh \"Cage\"\n{\n"
           "    point3f[] points = [(-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (-0.5, 0.5, 0.5), (0.5, 0.5, 0.5), "
           "(-0.5, 0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, -0.5, -0.5), (0.5, -0.5, -0.5)]\n"
           "    int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
           "    int[] faceVertexIndices = [0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, 6, 0, 2, 4]\n"
           "    uniform token subdivisionScheme = \"catmullClark\"\n"
           "    int[] creaseIndices = [2, 3, 3, 5, 5, 4, 4, 2, 0, 2, 1, 3]\n"
           "    int[] creaseLengths = [2, 2, 2, 2, 2, 2]\n"
           "    float[] creaseSharpnesses = [10, 10, 10, 10, 1.5, 1.5]\n}\n";
}

std::string creasedCubeUsda() {
    return std::string(kHeader) + ")\n\n"
           "def Xform \"World\"\n{\n    def Scope \"Looks\"\n    {\n" +
           previewMaterial("Ceramic", 0.55, 0.62, 0.72, 0.0, 0.4) +
           "    }\n\n    def \"Cube\" (\n        prepend apiSchemas = [\"MaterialBindingAPI\"]\n"
           "        prepend references = @./cages/creased_cube_cage.usda@\n    )\n    {\n"
           "        rel material:binding = </World/Looks/Ceramic>\n    }\n\n"
           "    def DomeLight \"Studio\"\n    {\n        float inputs:intensity = 1.5\n"
           "        asset inputs:texture:file = @./studio.hdr@\n"
           "        double3 xformOp:rotateXYZ = (0, 90, 0)\n"
           "        uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]\n    }\n}\n";
}

std::string base64(const std::vector<std::uint8_t>& b) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < b.size(); i += 3) {
        std::uint32_t v = std::uint32_t(b[i]) << 16;
        if (i + 1 < b.size()) v |= std::uint32_t(b[i + 1]) << 8;
        if (i + 2 < b.size()) v |= b[i + 2];
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += i + 1 < b.size() ? t[(v >> 6) & 63] : '=';
        out += i + 2 < b.size() ? t[v & 63] : '=';
    }
    return out;
}

void putFloats(std::vector<std::uint8_t>& b, std::initializer_list<float> fs) {
    for (float f : fs) {
        std::uint8_t x[4];
        std::memcpy(x, &f, 4);
        b.insert(b.end(), x, x + 4);
    }
}

// A beacon: a copper octahedron (flat shaded) standing on a white ceramic slab.
std::string beaconGltf() {
    using V = std::array<float, 3>;
    std::vector<V> pos, nrm;
    auto tri = [&](V a, V b, V c) {
        V u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        V n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (auto& x : n) x /= l;
        for (const V& p : {a, b, c}) pos.push_back(p), nrm.push_back(n);
    };
    // Octahedron centred at y = 0.7.
    V top{0, 1.3f, 0}, bot{0, 0.1f, 0}, px{0.45f, 0.7f, 0}, nx{-0.45f, 0.7f, 0}, pz{0, 0.7f, 0.45f}, nz{0, 0.7f, -0.45f};
    tri(top, pz, px), tri(top, px, nz), tri(top, nz, nx), tri(top, nx, pz);
    tri(bot, px, pz), tri(bot, nz, px), tri(bot, nx, nz), tri(bot, pz, nx);
    const std::size_t octVerts = pos.size();
    // Slab: a box 1.2 x 0.1 x 1.2 at y in [0, 0.1].
    const float s = 0.6f, h = 0.1f;
    V c[8] = {{-s, 0, -s}, {s, 0, -s}, {s, 0, s}, {-s, 0, s}, {-s, h, -s}, {s, h, -s}, {s, h, s}, {-s, h, s}};
    auto quad = [&](int a, int b, int cc, int d) { tri(c[a], c[b], c[cc]), tri(c[a], c[cc], c[d]); };
    quad(4, 7, 6, 5), quad(0, 1, 2, 3), quad(3, 2, 6, 7), quad(1, 0, 4, 5), quad(2, 1, 5, 6), quad(0, 3, 7, 4);
    const std::size_t slabVerts = pos.size() - octVerts;

    std::vector<std::uint8_t> buf;
    for (const auto& p : pos) putFloats(buf, {p[0], p[1], p[2]});
    for (const auto& n : nrm) putFloats(buf, {n[0], n[1], n[2]});
    const std::size_t posBytes = pos.size() * 12;
    auto accessor = [&](std::size_t offsetVerts, std::size_t count, bool normals, bool minmax) {
        std::string bv = normals ? "1" : "0";
        std::string a = "{\"bufferView\": " + bv + ", \"byteOffset\": " + std::to_string(offsetVerts * 12) +
                        ", \"componentType\": 5126, \"count\": " + std::to_string(count) + ", \"type\": \"VEC3\"";
        if (minmax) {
            float mn[3] = {1e9f, 1e9f, 1e9f}, mx[3] = {-1e9f, -1e9f, -1e9f};
            for (std::size_t i = offsetVerts; i < offsetVerts + count; ++i)
                for (int k = 0; k < 3; ++k) mn[k] = std::min(mn[k], pos[i][k]), mx[k] = std::max(mx[k], pos[i][k]);
            a += ", \"min\": [" + num(mn[0]) + ", " + num(mn[1]) + ", " + num(mn[2]) + "], \"max\": [" + num(mx[0]) +
                 ", " + num(mx[1]) + ", " + num(mx[2]) + "]";
        }
        return a + "}";
    };
    std::string j = "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"heliograph make_showroom\"},\n";
    j += "  \"scene\": 0,\n  \"scenes\": [{\"nodes\": [0]}],\n  \"nodes\": [{\"name\": \"Beacon\", \"mesh\": 0}],\n";
    j += "  \"meshes\": [{\"name\": \"Beacon\", \"primitives\": [\n";
    j += "    {\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1}, \"material\": 0},\n";
    j += "    {\"attributes\": {\"POSITION\": 2, \"NORMAL\": 3}, \"material\": 1}]}],\n";
    j += "  \"materials\": [\n";
    j += "    {\"name\": \"Copper\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.955, 0.638, 0.538, 1.0], "
         "\"metallicFactor\": 1.0, \"roughnessFactor\": 0.3}},\n";
    j += "    {\"name\": \"Ceramic\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.9, 0.9, 0.88, 1.0], "
         "\"metallicFactor\": 0.0, \"roughnessFactor\": 0.5}}],\n";
    j += "  \"accessors\": [\n    " + accessor(0, octVerts, false, true) + ",\n    " + accessor(0, octVerts, true, false) +
         ",\n    " + accessor(octVerts, slabVerts, false, true) + ",\n    " + accessor(octVerts, slabVerts, true, false) +
         "],\n";
    j += "  \"bufferViews\": [\n    {\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": " + std::to_string(posBytes) +
         "},\n    {\"buffer\": 0, \"byteOffset\": " + std::to_string(posBytes) + ", \"byteLength\": " +
         std::to_string(posBytes) + "}],\n";
    j += "  \"buffers\": [{\"byteLength\": " + std::to_string(buf.size()) +
         ", \"uri\": \"data:application/octet-stream;base64," + base64(buf) + "\"}]\n}\n";
    return j;
}

// Radiance RGBE, flat (uncompressed) scanlines: every reader accepts them.
std::array<std::uint8_t, 4> rgbe(float r, float g, float b) {
    float m = std::max(r, std::max(g, b));
    if (m < 1e-32f) return {0, 0, 0, 0};
    int e;
    float f = std::frexp(m, &e) * 256.0f / m;
    return {std::uint8_t(r * f), std::uint8_t(g * f), std::uint8_t(b * f), std::uint8_t(e + 128)};
}

// A studio: dark cool walls, a warm floor, a large soft box above-left, a strip light to the
// right and a small bright kicker behind. Lat-long: u = 0.5 is +Z, v = 0 is straight up.
std::vector<std::uint8_t> studioHdr(int w, int h) {
    std::string header = "#?RADIANCE\n# heliograph make_showroom: procedural studio\nFORMAT=32-bit_rle_rgbe\n\n-Y " +
                         std::to_string(h) + " +X " + std::to_string(w) + "\n";
    std::vector<std::uint8_t> out(header.begin(), header.end());
    const double pi = 3.14159265358979323846;
    for (int y = 0; y < h; ++y) {
        double theta = (y + 0.5) / h * pi;  // 0 = up
        for (int x = 0; x < w; ++x) {
            double phi = ((x + 0.5) / w - 0.5) * 2.0 * pi;  // 0 = +Z
            double dx = std::sin(theta) * std::sin(phi), dy = std::cos(theta), dz = std::sin(theta) * std::cos(phi);
            double up = std::max(0.0, dy);
            float r = float(0.05 + 0.10 * up), g = float(0.06 + 0.12 * up), b = float(0.08 + 0.16 * up);
            if (dy < 0) r = float(0.18 * -dy + 0.04), g = float(0.13 * -dy + 0.035), b = float(0.09 * -dy + 0.03);
            auto lobe = [&](double lx, double ly, double lz, double cosSize) {
                double l = std::sqrt(lx * lx + ly * ly + lz * lz);
                double c = (dx * lx + dy * ly + dz * lz) / l;
                return c > cosSize ? 1.0 : 0.0;
            };
            double box = lobe(-0.6, 0.8, 0.5, 0.93), strip = lobe(1.0, 0.2, -0.1, 0.985), kick = lobe(0.2, 0.4, -1.0, 0.995);
            r += float(18 * box + 6 * strip + 40 * kick);
            g += float(17 * box + 7 * strip + 36 * kick);
            b += float(15 * box + 9 * strip + 30 * kick);
            auto p = rgbe(r, g, b);
            out.insert(out.end(), p.begin(), p.end());
        }
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_showroom OUTDIR\n");
        return 2;
    }
    fs::path dir = argv[1];
    writeText(dir / "spheres.usda", spheresUsda());
    writeText(dir / "seed_spheres.usda", seedSpheresUsda());
    writeText(dir / "lighting" / "studio_dome.usda", studioDomeUsda());
    writeText(dir / "creased_cube.usda", creasedCubeUsda());
    writeText(dir / "cages" / "creased_cube_cage.usda", creasedCageUsda());
    writeText(dir / "beacon.gltf", beaconGltf());
    auto hdr = studioHdr(128, 64);
    std::ofstream(dir / "studio.hdr", std::ios::binary).write(reinterpret_cast<const char*>(hdr.data()), std::streamsize(hdr.size()));
    return 0;
}
