// Times refineMesh on a closed torus cage of U x V quads (default 400 x 250 = 100k faces).
//   subdivide_bench [level=2] [U=400] [V=250] [repeats=3]
#include "stages/subdivide/refine.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace heliograph;

int main(int argc, char** argv) {
    const int level = argc > 1 ? std::atoi(argv[1]) : 2;
    const int U = argc > 2 ? std::atoi(argv[2]) : 400;
    const int V = argc > 3 ? std::atoi(argv[3]) : 250;
    const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
    scene::Mesh m;
    m.name = "torus";
    for (int i = 0; i < U; ++i)
        for (int j = 0; j < V; ++j) {
            const float u = 6.2831853f * i / U, v = 6.2831853f * j / V;
            m.points.push_back({(2.0f + 0.7f * std::cos(v)) * std::cos(u), 0.7f * std::sin(v),
                                (2.0f + 0.7f * std::cos(v)) * std::sin(u)});
        }
    for (int i = 0; i < U; ++i)
        for (int j = 0; j < V; ++j) {
            const int i1 = (i + 1) % U, j1 = (j + 1) % V;
            m.faceVertexCounts.push_back(4);
            m.faceVertexIndices.insert(m.faceVertexIndices.end(), {i * V + j, i * V + j1, i1 * V + j1, i1 * V + j});
        }
    double best = 1e30;
    std::size_t tris = 0, verts = 0;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const scene::TriangleMesh t = subdivide::refineMesh(m, level);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::min(best, s);
        tris = t.indices.size() / 3;
        verts = t.positions.size();
        std::printf("run %d: %.3f s\n", r, s);
    }
    std::printf("cage %d faces, level %d: %zu triangles, %zu vertices, best %.3f s\n", U * V, level, tris, verts, best);
    return 0;
}
