// OpenUSD's multiDomeLights scene found this: a DomeLight whose texture is missing lights as a
// uniform dome of its colour, and a white one (colour 1, intensity 1) was taken for "no colour
// given" and left the 0.03 default ambient, so its sphere rendered black. Closed form: a uniform
// dome of radiance L on a Lambertian surface of albedo a gives outgoing radiance a * L, so a
// UsdPreviewSurface of diffuseColor 0.5 and no specular (ior 1: F0 = 0) reads 0.5 linear.
#include "formats/image/image_reader.h"
#include "tests/robustness/cli_runner.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {
void writeScene(const fs::path& file, const char* domeColor) {
    std::ofstream(file) << "#usda 1.0\n(\n    upAxis = \"Y\"\n)\n\n"
                           "def Sphere \"Ball\" (\n    prepend apiSchemas = [\"MaterialBindingAPI\"]\n)\n{\n"
                           "    rel material:binding = </Looks/Matte>\n}\n\n"
                           "def Scope \"Looks\"\n{\n    def Material \"Matte\"\n    {\n"
                           "        token outputs:surface.connect = </Looks/Matte/Surface.outputs:surface>\n"
                           "        def Shader \"Surface\"\n        {\n"
                           "            uniform token info:id = \"UsdPreviewSurface\"\n"
                           "            color3f inputs:diffuseColor = (0.5, 0.5, 0.5)\n"
                           "            float inputs:ior = 1\n"
                           "            float inputs:roughness = 1\n"
                           "            token outputs:surface\n        }\n    }\n}\n\n"
                           "def DomeLight \"Sky\"\n{\n"
                           "    color3f inputs:color = "
                        << domeColor << "\n    asset inputs:texture:file = @./missing.exr@\n}\n";
}
}  // namespace

TEST(UniformDome, AWhiteDomeWithoutItsTextureLightsByItsColour) {
    const fs::path dir = heliograph::test::scratchDir();
    writeScene(dir / "dome.usda", "(1, 1, 1)");
    const fs::path out = dir / "render";
    auto r = heliograph::robustness::runHeliograph(
        {"render", (dir / "dome.usda").string(), "-o", out.string(), "--frames", "1", "--size", "32x32", "--tonemap",
         "none", "--exr", "--no-key-light", "--cache", (dir / "cache").string()},
        std::chrono::seconds(300));
    ASSERT_EQ(r.status, 0) << heliograph::robustness::describe(r);
    const auto frame = heliograph::image::readImage(out / "frame.0001.exr");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.at(16, 16, c), 0.5f, 0.01f) << "channel " << c;
}
