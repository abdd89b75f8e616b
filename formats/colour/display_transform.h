// Which display transform frames go through: --ocio CONFIG > $OCIO > the built-in config, then
// --display / --view (each defaulting to the config's own default).
//
// With the built-in config the display is sRGB and the views are the renderer's tone curves
// (Neutral, ACES fitted, Raw = none), computed by its GPU display pass: OpenColorIO is not
// loaded. With a config file, OpenColorIO's CPU processor turns linear Rec.709 frames into the
// display's code values (encodeDisplay), which are then quantised to 8 bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace heliograph::colour {

struct DisplayRequest {
    std::string ocio;  // --ocio: a .ocio file, "builtin", or empty ($OCIO, else built-in)
    std::string display, view;
};

struct DisplayTransform {
    std::filesystem::path config;  // empty: the built-in config
    std::string display = "sRGB";
    std::string view = "Neutral";
    std::string key;  // everything the frames depend on: config content, display, view, OCIO's id
    bool builtin() const { return config.empty(); }
};

// The built-in config's views, as the renderer's tone curves.
enum class BuiltinView { Neutral, AcesFitted, Raw };
// "Neutral" | "ACES fitted" | "Raw" (also the --tonemap names neutral, aces, none); nullopt else.
bool parseBuiltinView(const std::string& name, BuiltinView& out);
std::string builtinViewName(BuiltinView v);

// ocioEnv: the value of $OCIO (nullptr or "" = unset). InputError naming the flag or the config
// when the display or view does not exist.
DisplayTransform resolveDisplay(const DisplayRequest& request, const char* ocioEnv);

// Frames through a config's display/view: `pixels` premultiplied linear RGBA floats (the
// renderer's target), exposure in EV, -> RGBA8 display code values, straight alpha.
std::vector<std::uint8_t> encodeDisplay(const float* linearRgba, std::size_t pixels, float exposureEv,
                                        const DisplayTransform& t);

}  // namespace heliograph::colour
