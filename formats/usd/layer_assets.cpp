#include "formats/usd/layer_assets.h"

namespace heliograph::usd {

namespace {

void collect(const Value& v, std::vector<std::string>& out) {
    // A lazy value is a numeric array: no asset path inside, and not worth decoding.
    if (std::holds_alternative<std::shared_ptr<const LazyValue>>(v.v)) return;
    if (auto* a = v.get<AssetPath>()) {
        if (!a->authored.empty()) out.push_back(a->authored);
    } else if (auto* r = v.get<Reference>()) {
        if (!r->assetPath.empty()) out.push_back(r->assetPath);
    } else if (auto* l = v.get<List>()) {
        for (const auto& x : l->items) collect(x, out);
    } else if (auto* d = v.dictionary()) {
        for (const auto& [k, x] : d->entries) collect(x, out);
    } else if (auto* t = v.timeSamples()) {
        for (const auto& s : t->samples) collect(s.value, out);
    } else if (auto* o = v.listOp()) {
        for (const ValueList* l : {&o->explicitItems, &o->prepended, &o->appended, &o->added})
            for (const auto& x : *l) collect(x, out);
    }
}

}  // namespace

std::vector<std::string> layerAssetPaths(const Layer& layer) {
    std::vector<std::string> out;
    for (const auto& [k, v] : layer.metadata) collect(v, out);
    for (const auto& [path, spec] : layer.specs)
        for (const auto& [k, v] : spec.fields) collect(v, out);
    return out;
}

}  // namespace heliograph::usd
