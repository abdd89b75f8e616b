// The asset paths a layer names, as written: sublayers, references and payloads (every list-op
// part), and every asset-valued field (attribute defaults and time samples, metadata, dictionary
// entries). For scanning a directory without composing it (scene discovery); numeric arrays are
// not touched, so a crate layer's arrays stay undecoded.
#pragma once

#include "formats/usd/layer.h"

#include <string>
#include <vector>

namespace heliograph::usd {

std::vector<std::string> layerAssetPaths(const Layer& layer);

}  // namespace heliograph::usd
