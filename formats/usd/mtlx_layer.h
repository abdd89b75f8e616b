// A MaterialX document (.mtlx, XML) presented as a USD layer, as OpenUSD's usdMtlx file format
// presents it, so references, variants and bindings into it compose like any other layer:
//
//   /MaterialX/Materials/<material>        Material; the shader node's authored input values are
//                                          promoted to it, `outputs:mtlx:surface` connects to
//     <shader>                             a Shader referencing </MaterialX/Shaders/<shader>>,
//                                          inputs connected to the material's (or a node graph)
//     <nodegraph>                          NodeGraph referencing </MaterialX/NodeGraphs/<graph>>
//     NodeGraphs                           referencing </MaterialX/NodeGraphs> (graphless nodes)
//   /MaterialX/Shaders/<shader>            info:id = its nodedef (ND_standard_surface_surfaceshader)
//   /MaterialX/NodeGraphs/<graph>/<node>   NodeGraph of Shader nodes (info:id ND_image_color3, ...)
//   /MaterialX/NodeGraphs/<node>           nodes outside any node graph
//
// Input values become typed attributes (color3 -> color3f, filename -> asset with the element's
// fileprefix applied, so it resolves against the document); `colorspace` becomes the attribute's
// colorSpace (and the document's, customLayerData colorSpace), as OpenUSD writes them. A 1.38
// input's `channels` becomes a swizzle node between the two (OpenUSD drops it with a warning).
// Looks, collections, variant sets, includes and legacy <shaderref> materials are not presented:
// the layer's warnings say what was left out.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "formats/usd/layer.h"

namespace heliograph::usd {

// True for identifiers the MaterialX reader takes (".mtlx", also as a package member).
bool isMtlxIdentifier(const std::string& identifier);

// Parses `xml` (the document's bytes). Malformed XML, a root other than <materialx> and
// duplicate element names are InputErrors at the element's line:column in `identifier`.
std::shared_ptr<Layer> readMtlxLayer(std::string_view xml, const std::string& identifier);

}  // namespace heliograph::usd
