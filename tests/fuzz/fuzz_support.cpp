#include "tests/fuzz/fuzz_support.h"

#include "stages/subdivide/refine.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace heliograph::fuzz {

namespace fs = std::filesystem;

const fs::path& scratch() {
    static const fs::path dir = [] {
        std::error_code ec;
        fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        fs::path d = base / ("heliograph-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

fs::path writeScratch(const std::string& name, std::string_view bytes) {
    fs::path p = scratch() / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
}

void refineSmallMeshes(const scene::Scene& scene) {
    for (const auto& mesh : scene.meshes) {
        if (mesh.faceVertexIndices.size() > 20000 || mesh.points.size() > 20000) continue;
        std::vector<std::string> warnings;
        subdivide::RefineOptions options;
        options.source = "fuzz";
        options.warnings = &warnings;
        options.wantTangents = true;
        subdivide::refineMesh(mesh, 0, options);
        if (mesh.faceVertexIndices.size() <= 64) subdivide::refineMesh(mesh, 1, options);
    }
}

}  // namespace heliograph::fuzz
