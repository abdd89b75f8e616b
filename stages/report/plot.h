// Error-against-time plots for `heliograph report`: log-log scatter lines, one colour per
// method (a variant of a method in its colour, hollow and dashed), the default point ringed,
// drawn into an RGBA8 image, labels by OpenImageIO (they need the DejaVu font from
// fonts-dejavu-core; without it the plot is drawn unlabelled).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace heliograph::report {

struct Series {
    std::string name;
    glm::vec3 color{1.0f};
    std::vector<std::pair<double, double>> points;  // (milliseconds, relative error)
    int highlight = -1;                             // index of the default point, -1: none
    bool hollow = false;  // drawn with open markers and a dashed line (a variant of a same-coloured series)
};

// RGBA8, width x height. x: time (ms, log10), y: error (log10).
std::vector<std::uint8_t> plotErrorAgainstTime(const std::vector<Series>& series, const std::string& title,
                                               int width = 1000, int height = 600);

}  // namespace heliograph::report
