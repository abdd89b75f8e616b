#include "stages/bake/sky_params.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace heliograph::bake {
namespace {

std::vector<float> numbers(const std::string& key, const std::string& value, std::size_t count) {
    std::vector<float> out;
    std::size_t start = 0;
    while (start <= value.size()) {
        std::size_t end = value.find(',', start);
        if (end == std::string::npos) end = value.size();
        std::string item = value.substr(start, end - start);
        float f = 0;
        auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), f);
        if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(f))
            throw std::invalid_argument(fmt::format("sky parameter '{}': '{}' is not a number", key, item));
        out.push_back(f);
        start = end + 1;
    }
    if (out.size() != count)
        throw std::invalid_argument(fmt::format("sky parameter '{}' takes {} number{}, got {}", key, count,
                                                count == 1 ? "" : "s", out.size()));
    return out;
}

glm::vec3 colour(const std::string& key, const std::string& value) {
    auto v = numbers(key, value, 3);
    for (float c : v)
        if (c < 0) throw std::invalid_argument(fmt::format("sky parameter '{}' must not be negative", key));
    return {v[0], v[1], v[2]};
}

}  // namespace

glm::dvec3 SkyParams::sunDirection() const {
    double e = sunElevation * std::numbers::pi / 180.0, a = sunAzimuth * std::numbers::pi / 180.0;
    return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

std::string SkyParams::canonical() const {
    return fmt::format("sun={:.6g},{:.6g} zenith={:.6g},{:.6g},{:.6g} horizon={:.6g},{:.6g},{:.6g} "
                       "ground={:.6g},{:.6g},{:.6g} size={:.6g} intensity={:.6g} color={:.6g},{:.6g},{:.6g}",
                       sunElevation, sunAzimuth, zenith.x, zenith.y, zenith.z, horizon.x, horizon.y, horizon.z,
                       ground.x, ground.y, ground.z, sunSize, sunIntensity, sunColor.x, sunColor.y, sunColor.z);
}

SkyParams parseSkyParams(const std::string& text) {
    SkyParams p;
    std::string normalized = text;
    for (char& c : normalized)
        if (c == ';') c = ' ';
    std::istringstream in(normalized);
    std::string item;
    while (in >> item) {
        auto eq = item.find('=');
        if (eq == std::string::npos)
            throw std::invalid_argument(fmt::format("sky parameter '{}' needs the form key=value", item));
        std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        if (key == "sun") {
            auto v = numbers(key, value, 2);
            if (v[0] < -90 || v[0] > 90)
                throw std::invalid_argument("sky parameter 'sun': elevation must be within [-90, 90] degrees");
            p.sunElevation = v[0];
            p.sunAzimuth = v[1];
        } else if (key == "zenith") {
            p.zenith = colour(key, value);
        } else if (key == "horizon") {
            p.horizon = colour(key, value);
        } else if (key == "ground") {
            p.ground = colour(key, value);
        } else if (key == "color" || key == "colour") {
            p.sunColor = colour(key, value);
        } else if (key == "size") {
            p.sunSize = numbers(key, value, 1)[0];
            if (p.sunSize <= 0 || p.sunSize > 90)
                throw std::invalid_argument("sky parameter 'size' must be within (0, 90] degrees");
        } else if (key == "intensity") {
            p.sunIntensity = numbers(key, value, 1)[0];
            if (p.sunIntensity < 0) throw std::invalid_argument("sky parameter 'intensity' must not be negative");
        } else {
            throw std::invalid_argument(fmt::format(
                "unknown sky parameter '{}' (known: sun, zenith, horizon, ground, color, size, intensity)", key));
        }
    }
    return p;
}

}  // namespace heliograph::bake
