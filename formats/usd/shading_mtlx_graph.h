// MaterialX node networks (Shader prims whose info:id is a standard-library nodedef, ND_*, as
// the MaterialX layer presents them) folded into InputSignals: image, tiledimage, texcoord,
// normalmap, constant, multiply, add, subtract, divide, mix, dot, extract, convert, swizzle,
// separateN, combineN and geompropvalue. A node that does not fold (a texture times a texture,
// an unknown node) is a warning naming the node and the fallback taken, never an error.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "formats/usd/shading_signal.h"
#include "formats/usd/stage.h"

namespace heliograph::usd {

class MtlxNodeReader {
public:
    MtlxNodeReader(const Stage& stage, std::vector<std::string>& warnings) : stage_(stage), warnings_(warnings) {}

    // The signal behind input `input` ("inputs:base_color") of `shader`: the MaterialX nodes it
    // is connected to, the interface value it is connected to, or its own value; Unset when none
    // of them is authored. `width` is the input's component count.
    InputSignal input(const Prim& shader, const std::string& input, int width, int depth = 0);
    // The signal a node's output carries (`output` is "outputs:out" or a named output).
    InputSignal node(const Prim& node, const std::string& output, int depth);

    // Warns once per node (a node feeding several inputs is read several times).
    void warn(const Prim& node, const std::string& message);

private:
    InputSignal inputOr(const Prim& node, const std::string& name, int width, glm::vec4 fallback, int depth);
    std::string stringInput(const Prim& node, const std::string& name, const std::string& fallback);
    InputSignal image(const Prim& node, int width, bool tiled, int depth);
    InputSignal texcoordOf(const Prim& node, const std::string& input, int depth);
    InputSignal normalMap(const Prim& node, int depth);
    InputSignal arithmetic(const Prim& node, const std::string& category, int width, int depth);
    InputSignal mix(const Prim& node, int width, int depth);
    InputSignal select(const Prim& node, InputSignal in, const std::string& channels, int width);
    InputSignal convert(const Prim& node, InputSignal in, int width);
    InputSignal combine(const Prim& node, int width, int depth);
    InputSignal primvar(const Prim& node, const std::string& name, int width, int depth);

    const Stage& stage_;
    std::vector<std::string>& warnings_;
    std::set<std::string> warned_;
};

// Components of a USD attribute value type ("color3f" 3, "float" 1, "float2" 2), 0 if unknown.
int valueTypeWidth(const std::string& usdTypeName);

}  // namespace heliograph::usd
