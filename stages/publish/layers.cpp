#include "stages/publish/layers.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace heliograph::publish {

std::string usdNumber(double v) {
    if (v == 0.0) return "0";  // also folds -0
    for (int precision = 6; precision <= 17; ++precision) {
        std::string s = fmt::format("{:.{}g}", v, precision);
        if (std::stod(s) == v) return s;
    }
    return fmt::format("{:.17g}", v);
}

namespace {
std::string tuple3(const glm::dvec3& v) {
    return fmt::format("({}, {}, {})", usdNumber(v.x), usdNumber(v.y), usdNumber(v.z));
}

std::string matrix4(const std::array<double, 16>& m) {
    std::string s = "(";
    for (int r = 0; r < 4; ++r) {
        s += fmt::format("({}, {}, {}, {})", usdNumber(m[4 * r]), usdNumber(m[4 * r + 1]), usdNumber(m[4 * r + 2]),
                         usdNumber(m[4 * r + 3]));
        if (r < 3) s += ", ";
    }
    return s + ")";
}
}  // namespace

std::string turntableUsda(const TurntableLayer& t) {
    const std::uint32_t n = std::max(1u, t.frames);
    std::string spin = t.zUp ? "rotateZ" : "rotateY";
    std::string samples;
    // Time code = frame number, so `usdrecord --frames first:last` names its images as we do.
    for (std::uint32_t i = 0; i < n; ++i)
        samples += fmt::format("            {}: {},\n", t.firstFrame + i, usdNumber(360.0 * double(i) / double(n)));
    // USD camera lenses are in tenths of a scene unit; keep the default vertical aperture and
    // choose the focal length that gives the renderer's field of view.
    const double vAperture = 15.2908;
    const double focal = vAperture / (2.0 * std::tan(t.verticalFov / 2.0));
    std::string out;
    out += "#usda 1.0\n(\n";
    out += "    defaultPrim = \"Turntable\"\n";
    out += fmt::format("    endTimeCode = {}\n", t.firstFrame + n - 1);
    out += fmt::format("    framesPerSecond = {}\n", usdNumber(t.framesPerSecond));
    out += fmt::format("    metersPerUnit = {}\n", usdNumber(t.metersPerUnit));
    out += fmt::format("    startTimeCode = {}\n", t.firstFrame);
    out += "    subLayers = [\n        @./lighting.usda@\n    ]\n";
    out += fmt::format("    timeCodesPerSecond = {}\n", usdNumber(t.framesPerSecond));
    out += fmt::format("    upAxis = \"{}\"\n", t.zUp ? "Z" : "Y");
    out += ")\n\n";
    out += "def Xform \"Turntable\" (\n    customData = {\n";
    out += fmt::format("        string \"heliograph:sceneHash\" = \"{}\"\n", t.sceneHash);
    out += fmt::format("        string \"heliograph:loop\" = \"{} frames, {}: 0 .. 360*(n-1)/n degrees; frame n "
                       "would repeat frame 0\"\n",
                       n, spin);
    out += "    }\n)\n{\n";
    out += fmt::format("    def Xform \"Asset\" (\n        prepend references = @{}@\n    )\n    {{\n", t.assetPath);
    out += fmt::format("        float xformOp:{}.timeSamples = {{\n{}        }}\n", spin, samples);
    out += fmt::format("        double3 xformOp:translate:pivot = {}\n", tuple3(t.pivot));
    out += fmt::format("        uniform token[] xformOpOrder = [\"xformOp:translate:pivot\", \"xformOp:{}\", "
                       "\"!invert!xformOp:translate:pivot\"]\n",
                       spin);
    out += "    }\n\n";
    out += "    def Camera \"Camera\"\n    {\n";
    out += fmt::format("        float2 clippingRange = ({}, {})\n", usdNumber(float(t.nearClip)), usdNumber(float(t.farClip)));
    out += fmt::format("        float focalLength = {}\n", usdNumber(float(focal)));
    out += fmt::format("        float horizontalAperture = {}\n", usdNumber(float(vAperture * t.aspect)));
    out += "        token projection = \"perspective\"\n";
    out += fmt::format("        float verticalAperture = {}\n", usdNumber(float(vAperture)));
    out += fmt::format("        matrix4d xformOp:transform = {}\n", matrix4(t.cameraEyeToWorld));
    out += "        uniform token[] xformOpOrder = [\"xformOp:transform\"]\n";
    out += "    }\n}\n";
    return out;
}

std::string lightingUsda(const LightingLayer& l) {
    std::string out;
    out += "#usda 1.0\n(\n    defaultPrim = \"Lighting\"\n";
    out += fmt::format("    metersPerUnit = {}\n", usdNumber(l.metersPerUnit));
    out += fmt::format("    upAxis = \"{}\"\n)\n\n", l.zUp ? "Z" : "Y");
    out += "def Xform \"Lighting\"\n{\n";
    // With the asset's own DomeLight the products hang on a Scope: one light in the stage.
    const char* holder = l.sceneDome ? "Scope \"Environment\"" : "DomeLight \"Environment\"";
    out += fmt::format("    def {} (\n        customData = {{\n            dictionary heliograph = {{\n", holder);
    auto entry = [&](const char* name, const std::string& value) {
        if (!value.empty()) out += fmt::format("                string {} = \"{}\"\n", name, value);
    };
    if (l.constantAmbient) {
        entry("environment", "constant ambient");
    } else {
        entry("brdfLutHash", l.brdfLutHash);
        entry("environment", l.environment);
        entry("environmentHash", l.environmentHash);
        entry("irradianceHash", l.irradianceHash);
        entry("radianceHash", l.radianceHash);
        entry("sourceHash", l.sourceHash);
        entry("specularHash", l.specularHash);
    }
    out += "            }\n        }\n    )\n    {\n";
    if (l.constantAmbient && !l.sceneDome) {
        out += fmt::format("        color3f inputs:color = {}\n", tuple3(glm::dvec3(l.ambient)));
        out += "        float inputs:intensity = 1\n";
    } else if (!l.constantAmbient) {
        if (!l.sceneDome) {
            out += fmt::format("        color3f inputs:color = {}\n", tuple3(glm::dvec3(l.color)));
            out += fmt::format("        float inputs:intensity = {}\n", usdNumber(l.intensity));
            out += fmt::format("        asset inputs:texture:file = @{}@\n", l.radianceFile);
            out += "        token inputs:texture:format = \"latlong\"\n";
        } else {
            out += fmt::format("        custom asset pipeline:ibl:radiance = @{}@\n", l.radianceFile);
        }
        auto asset = [&](const char* name, const std::string& file) {
            if (!file.empty()) out += fmt::format("        custom asset pipeline:ibl:{} = @{}@\n", name, file);
        };
        asset("brdfLut", l.brdfLutFile);
        asset("environment", l.environmentFile);
        asset("irradiance", l.irradianceFile);
        asset("specular", l.specularFile);
        out += fmt::format("        custom int pipeline:ibl:specularMipCount = {}\n", l.specularMipCount);
        if (!l.sceneDome) {
            const auto& r = l.rotation;
            // Row-vector convention: row i of the USD matrix is the image of axis i.
            std::array<double, 16> m{r[0], r[3], r[6], 0, r[1], r[4], r[7], 0, r[2], r[5], r[8], 0, 0, 0, 0, 1};
            out += fmt::format("        matrix4d xformOp:transform = {}\n", matrix4(m));
            out += "        uniform token[] xformOpOrder = [\"xformOp:transform\"]\n";
        }
    }
    out += "    }\n}\n";
    return out;
}

}  // namespace heliograph::publish
