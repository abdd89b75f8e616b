// Reading a lat-long reduced by a power of two on the way in (latlong_loader.h): the file is read
// in bands of whole output rows, each band converted and repaired as readLatLong would and then
// box-filtered, so a 16k source never exists in memory as floats; only the reduced image does.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <vector>

#include "formats/image/latlong_loader.h"
#include "pipeline/core/error.h"

namespace heliograph::image {
namespace {

constexpr int kChannels = 4;

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

// The box filter of one lat-long, fed band by band. Rows are weighted by their solid angle
// (cos theta0 - cos theta1), so a reduced texel carries exactly the power of the f x f texels it
// replaces; columns have equal solid angle within a row.
class Reducer {
public:
    Reducer(int width, int height, std::uint32_t factor, int colourChannels)
        : w_(width), h_(height), f_(int(factor)), colours_(colourChannels), maxFinite_(colourChannels, 0.0f) {
        out_.width = width / f_;
        out_.height = height / f_;
        out_.channels = kChannels;
        out_.pixels.assign(std::size_t(out_.width) * out_.height * kChannels, 1.0f);
        acc_.resize(std::size_t(out_.width) * colours_);
    }

    // Rows [y0, y0 + rows) of the source, RGBA as read (colour channels not yet repaired);
    // y0 and rows are multiples of the factor.
    void addBand(std::vector<float>& band, int y0, int rows, PixelRepairs& repairs) {
        for (int r = 0; r < rows; r += f_) addOutputRow(band.data() + std::size_t(r) * w_ * kChannels, y0 + r, repairs);
    }

    FloatImage finish() {
        // repairPixels replaces +Inf by its channel's largest finite value over the whole image,
        // known only now: each output float adds that value times the weight of its +Inf samples.
        for (std::size_t i = 0; i < infWeight_.size(); ++i)
            if (infWeight_[i] > 0.0f)
                out_.pixels[i / colours_ * kChannels + i % colours_] += infWeight_[i] * maxFinite_[i % colours_];
        if (colours_ == 1)
            for (std::size_t i = 0; i < out_.pixels.size(); i += kChannels)
                out_.pixels[i + 1] = out_.pixels[i + 2] = out_.pixels[i];
        return std::move(out_);
    }

private:
    void addOutputRow(float* rows, int y, PixelRepairs& repairs) {
        std::vector<double> weight(f_);
        double wsum = 0.0;
        for (int j = 0; j < f_; ++j) {
            const double t0 = std::numbers::pi * (y + j) / h_, t1 = std::numbers::pi * (y + j + 1) / h_;
            weight[j] = std::cos(t0) - std::cos(t1);
            wsum += weight[j];
        }
        const double norm = 1.0 / (wsum * f_);
        const std::size_t outRow = std::size_t(y / f_) * out_.width;
        std::fill(acc_.begin(), acc_.end(), 0.0);
        for (int j = 0; j < f_; ++j) {
            const double wj = weight[j] * norm;
            float* px = rows + std::size_t(j) * w_ * kChannels;
            for (int x = 0; x < w_; ++x, px += kChannels)
                for (int c = 0; c < colours_; ++c) {
                    const float v = repair(px[c], c, repairs);
                    if (std::isinf(v)) {
                        if (infWeight_.empty())
                            infWeight_.assign(std::size_t(out_.width) * out_.height * colours_, 0.0f);
                        infWeight_[(outRow + x / f_) * colours_ + c] += float(wj);
                    } else
                        acc_[std::size_t(x / f_) * colours_ + c] += wj * v;
                }
        }
        for (int x = 0; x < out_.width; ++x)
            for (int c = 0; c < colours_; ++c)
                out_.pixels[(outRow + x) * kChannels + c] = float(acc_[std::size_t(x) * colours_ + c]);
    }

    // repairPixels' rules and counts; +Inf is returned as is (finish() adds its replacement).
    float repair(float v, int c, PixelRepairs& repairs) {
        if (std::isnan(v)) return ++repairs.nan, 0.0f;
        if (std::isinf(v)) return v > 0 ? (++repairs.posInf, v) : (++repairs.negInf, 0.0f);
        maxFinite_[c] = std::max(maxFinite_[c], v);
        if (v < 0.0f) return ++repairs.negative, 0.0f;
        return v;
    }

    int w_, h_, f_, colours_;
    FloatImage out_;
    std::vector<double> acc_;
    std::vector<float> maxFinite_;
    std::vector<float> infWeight_;  // per output float, the weight of its +Inf samples (if any)
};

}  // namespace

std::uint32_t latLongReductionLimit(const ImageHeader& header) {
    std::uint32_t f = 1;
    while (header.height > 0 && header.height % (2 * f) == 0 && header.width % (2 * f) == 0) f *= 2;
    return f;
}

LatLongImage readLatLongReduced(LatLongFile&& f, std::uint32_t factor) {
    if (factor <= 1) return readLatLong(std::move(f));
    ImageFile in = std::move(f.in);
    const ImageHeader spec = in.header();
    const std::string file = in.name();
    if (!std::has_single_bit(factor) || factor > latLongReductionLimit(spec))
        throw std::logic_error("readLatLongReduced: the factor must be a power of two dividing the image");
    const int colourChannels = spec.channels >= 3 ? 3 : 1;
    LatLongImage result;
    result.path = file;
    Reducer reducer(spec.width, spec.height, factor, colourChannels);
    if (spec.orientation != 1) {
        // Reoriented files (EXIF: 8-bit images, small in practice) are read whole, then reduced.
        LatLongImage whole = readLatLong(LatLongFile{std::move(in)});
        result.repairs = whole.repairs;
        PixelRepairs none;
        reducer.addBand(whole.image.pixels, 0, spec.height, none);
        result.image = reducer.finish();
        return result;
    }
    // Bands of whole output rows, whole tiles for a tiled file, ~64 rows otherwise.
    int rows = int(factor);
    if (spec.tileHeight > 0) rows = std::lcm(rows, spec.tileHeight);
    rows *= std::max(1, 64 / rows);
    const bool srgb = colourChannels == 3 && spec.eightBit;
    std::vector<float> band(std::size_t(spec.width) * rows * kChannels);
    for (int y0 = 0; y0 < spec.height; y0 += rows) {
        const int n = std::min(rows, spec.height - y0);
        in.read(y0, y0 + n, 0, colourChannels, band.data(), std::ptrdiff_t(kChannels * sizeof(float)));
        if (srgb)
            for (std::size_t i = 0; i < std::size_t(spec.width) * n * kChannels; i += kChannels)
                for (int c = 0; c < 3; ++c) band[i + c] = srgbToLinear(band[i + c]);
        reducer.addBand(band, y0, n, result.repairs);
    }
    result.image = reducer.finish();
    return result;
}

}  // namespace heliograph::image
