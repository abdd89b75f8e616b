#include "stages/environment/environment_artifact.h"

#include "formats/image/image_writers.h"
#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/texel_packing.h"
#include "pipeline/gpu/buffer.h"
#include "pipeline/gpu/compute.h"
#include "stages/bake/bake_products.h"
#include "stages/bake/host_cube.h"
#include "stages/environment/environment_stages.h"

#include <cstring>
#include <stdexcept>

namespace heliograph::environment {
using nlohmann::json;

namespace {
constexpr std::uint32_t kRgba32f = 109;  // VK_FORMAT_R32G32B32A32_SFLOAT

// Each float level is freed as it is packed: a 1024^2 cube chain is 134 MiB in each form.
std::vector<std::uint8_t> cubeKtx2(bake::HostTexture t, const std::string& role) {
    if (t.channels != 4 || t.faces != 6) throw std::logic_error("environment products are RGBA cubes");
    ktx2::Texture k;
    k.vkFormat = kRgba32f;
    k.width = t.width;
    k.height = t.height;
    k.faceCount = 6;
    k.levelCount = t.mips;
    for (auto& level : t.levels) {
        k.levels.push_back(ktx2::packFloat(level));
        std::vector<float>().swap(level);
    }
    k.keyValues["heliograph.role"] = role;
    return ktx2::encode(k);
}
}  // namespace

void saveEnvironment(const bake::Baker& baker, const Environment& env, const json& info, engine::ArtifactWriter& out) {
    // One product on the host at a time, each freed once written (peak memory of large bakes).
    bake::HostTexture cube = baker.readback(*env.env_cube);
    const std::uint32_t cubeSize = cube.width;
    {
        // The lat-long at four texels per face width keeps the cube's detail along the equator.
        std::uint32_t w = std::max(8u, 4 * cube.width);
        image::FloatImage img{int(w), int(w / 2), 3, bake::cubeToLatLong(cube, 0, w)};
        image::writeExr(out.dir() / kRadianceExrFile, img);
        out.adopt(kRadianceExrFile);
    }
    out.write(kEnvCubeFile, cubeKtx2(std::move(cube), "environment"));
    out.write(kIrradianceFile, cubeKtx2(baker.readback(*env.irradiance), "irradiance"));
    out.write(kPrefilteredFile, cubeKtx2(baker.readback(*env.prefiltered), "prefiltered"));
    json manifest = info;
    manifest["prefiltered_mip_count"] = env.prefiltered_mip_count;
    manifest["cube_size"] = cubeSize;
    manifest["conventions"] = {
        {"cube_faces", "Vulkan layers 0..5 = +X -X +Y -Y +Z -Z"},
        {"latlong", "USD DomeLight / OpenEXR: image centre +Z, u=0.25 -> +X, top row +Y"},
        {"irradiance", "E/pi (pre-divided by pi: multiply by albedo directly)"},
        {"roughness_mapping", "prefiltered mip i holds GGX roughness i/(mips-1)"}};
    out.write(kManifestFile, manifest.dump(1) + "\n");
}

bake::HostTexture readCube(const engine::ArtifactReader& in, const std::string& name) {
    ktx2::Texture k = ktx2::decode(in.read(name), name);
    if (k.vkFormat != kRgba32f || k.faceCount != 6 || k.width != k.height)
        throw std::runtime_error(name + ": not an RGBA32F cube");
    bake::HostTexture t;
    t.width = t.height = k.width;
    t.faces = 6;
    t.mips = k.levelCount;
    t.channels = 4;
    for (const auto& level : k.levels) t.levels.push_back(ktx2::unpackFloat(level));
    return t;
}

bake::HostTexture readLut(const engine::ArtifactReader& in) {
    ktx2::Texture k = ktx2::decode(in.read(kLutFile), kLutFile);
    if (k.vkFormat != 83 || k.width != k.height || k.levelCount != 1 || k.faceCount != 1)
        throw std::runtime_error(std::string(kLutFile) + " has the wrong shape");
    bake::HostTexture t;
    t.width = t.height = k.width;
    t.channels = 2;
    t.levels.push_back(ktx2::unpackHalf(k.levels[0]));
    return t;
}

namespace {
bake::SourceInfo sourceInfo(const json& s) {
    bake::SourceInfo info;
    info.type = s.value("type", "");
    info.path = s.value("path", "");
    info.contentHash = s.value("content_hash", "");
    info.width = s.value("width", 0u);
    info.height = s.value("height", 0u);
    if (s.contains("repairs")) info.repairs = s["repairs"];
    info.skyParameters = s.value("sky", "");
    return info;
}

std::vector<bake::PassTiming> passesOf(const json& passes) {
    std::vector<bake::PassTiming> out;
    for (const auto& p : passes)
        out.push_back({p.at("pass").get<std::string>(), p.at("gpu_ms").get<double>(), p.at("wall_ms").get<double>()});
    return out;
}
}  // namespace

json writeProducts(const std::filesystem::path& dir, const engine::ArtifactReader& env, const engine::ArtifactReader& lut,
                   bool exr, bool lutRan, double lutSeconds, json extra) {
    const json record = json::parse(env.readText(kBakeRecordFile));
    bake::HostProducts host;
    host.environment = readCube(env, kEnvCubeFile);
    host.irradiance = readCube(env, kIrradianceFile);
    host.prefiltered = readCube(env, kPrefilteredFile);
    host.brdfLut = readLut(lut);
    host.parameters = record.at("parameters");
    host.passes = passesOf(record.at("passes"));
    host.device = record.at("device");
    if (lutRan)
        for (const auto& p : passesOf(json::parse(lut.readText(kBakeRecordFile)).at("passes"))) host.passes.push_back(p);
    else
        host.passes.push_back({"brdf_lut (cached)", 0.0, 1000.0 * lutSeconds});
    if (record.contains("error_estimate")) extra["error_estimate"] = record["error_estimate"];
    // How the cube size was chosen and what the host reduced the source to (bake records since
    // the host reduction; older ones hold only the sizes).
    if (record.contains("plan")) extra["plan"] = record["plan"];
    return bake::writeBakeProducts(dir, host, sourceInfo(record.at("source")), {exr}, std::move(extra));
}

std::shared_ptr<const gpu::Texture> uploadCube(const std::shared_ptr<const gpu::Device>& device, gpu::TexturePool& pool,
                                               std::span<const std::uint8_t> bytes, const std::string& name) {
    ktx2::Texture k = ktx2::decode(bytes, name);
    if (k.vkFormat != kRgba32f || k.faceCount != 6 || k.width != k.height)
        throw std::runtime_error(name + ": not an RGBA32F cube");
    auto tex = pool.allocCubemap(k.width, VK_FORMAT_R32G32B32A32_SFLOAT, k.levelCount,
                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    VkDeviceSize total = 0;
    std::vector<VkDeviceSize> offsets;
    for (const auto& level : k.levels) {
        offsets.push_back(total);
        total += level.size();
    }
    gpu::Buffer staging(device, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    for (std::size_t m = 0; m < k.levels.size(); ++m)
        std::memcpy(static_cast<std::uint8_t*>(staging.mapped()) + offsets[m], k.levels[m].data(), k.levels[m].size());
    device->submitAndWait([&](VkCommandBuffer cmd) {
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        for (std::uint32_t m = 0; m < k.levelCount; ++m) gpu::copyBufferToTexture(cmd, staging, offsets[m], *tex, m);
        gpu::imageBarrier(cmd, *tex, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });
    return tex;
}

EnvironmentPtr loadEnvironment(const engine::ArtifactReader& in, const std::shared_ptr<const gpu::Device>& device,
                               gpu::TexturePool& pool) {
    json manifest = json::parse(in.readText(kManifestFile));
    auto env = std::make_shared<Environment>();
    env->env_cube = uploadCube(device, pool, in.read(kEnvCubeFile), kEnvCubeFile);
    env->irradiance = uploadCube(device, pool, in.read(kIrradianceFile), kIrradianceFile);
    env->prefiltered = uploadCube(device, pool, in.read(kPrefilteredFile), kPrefilteredFile);
    env->prefiltered_mip_count = manifest.at("prefiltered_mip_count").get<std::uint32_t>();
    if (env->prefiltered_mip_count != env->prefiltered->desc().mipCount)
        throw std::runtime_error("environment.json disagrees with prefiltered.ktx2 about the mip count");
    return env;
}

}  // namespace heliograph::environment
