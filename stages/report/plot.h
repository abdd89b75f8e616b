// Error-against-time plots for `heliograph report`: log-log scatter lines, one colour per
// method, the default point ringed, drawn into an RGBA8 image with OpenImageIO (labels need the
// DejaVu font from fonts-dejavu-core; without it the plot is drawn unlabelled).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace heliograph::report {

struct Series {
    std::string name;
    glm::vec3 color{1.0f};
    std::vector<std::pair<double, double>> points;  // (milliseconds, relative error)
    int highlight = -1;                             // index of the default point, -1: none
};

// RGBA8, width x height. x: time (ms, log10), y: error (log10).
std::vector<std::uint8_t> plotErrorAgainstTime(const std::vector<Series>& series, const std::string& title,
                                               int width = 900, int height = 600);

}  // namespace heliograph::report
