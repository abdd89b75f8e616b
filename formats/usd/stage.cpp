#include "formats/usd/stage.h"

#include "formats/usd/crate.h"
#include "formats/usd/mtlx_layer.h"
#include "formats/usd/parser.h"
#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "formats/usd/parser.h"
#include "formats/usd/pcp_layer_stack.h"
#include "formats/usd/pcp_prim_index.h"
#include "pipeline/core/error.h"

namespace fs = std::filesystem;

namespace heliograph::usd {

namespace {
constexpr int kMaxPrimDepth = 512;

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
}  // namespace

std::shared_ptr<Layer> readLayer(const std::string& resolved, AssetResolver& resolver) {
    std::string id = resolved;
    std::string pkg, member;
    if (!splitPackagePath(id, pkg, member) && endsWith(lower(id), ".usdz")) {
        auto package = resolver.package(id);
        id = id + "[" + package->members().front().name + "]";
    }
    auto bytes = resolver.bytes(id);
    if (!bytes) throw InputError(id, "cannot read layer");
    // Crate or text by the first bytes, never by the extension (OpenUSD's .usd format sniffs the
    // same way; a package member too).
    if (isCrate(bytes->data)) return readCrate(std::move(*bytes), id);
    if (isMtlxIdentifier(id)) return readMtlxLayer(bytes->data, id);
    // A glTF file named by a layer (a published turntable.usda of a glTF scene references it):
    // OpenUSD reads it only through a glTF file-format plugin, and so far we have none.
    const std::string ext = lower(fs::path(id).extension().string());
    if (ext == ".gltf" || ext == ".glb")
        throw InputError(id, "a glTF file, not a USD layer: USD opens it only through a glTF file-format plugin, "
                             "which Heliograph does not have (`heliograph inspect` or `render` it as a scene)");
    return parseUsda(bytes->data, id);
}

// Layers, layer stacks and prim indexes of one stage (the stage's PcpCache).
struct Stage::Composer : pcp::IndexContext {
    Stage& stage;
    std::map<std::string, std::shared_ptr<const Layer>> layers;
    std::map<std::string, std::unique_ptr<pcp::LayerStack>> stacks;
    const pcp::LayerStack* root = nullptr;
    std::shared_ptr<const Layer> session;
    std::map<SdfPath, std::shared_ptr<const pcp::PrimIndex>> indexes;
    pcp::IndexInputs inputs;
    pcp::LayerStackOptions stackOptions;

    explicit Composer(Stage& s) : stage(s) {}

    // Opens a layer named by an arc. A file that is not there is a composition error (the arc
    // is dropped); a path outside the asset root and malformed text stop the run.
    std::shared_ptr<const Layer> openLayer(const std::string& authored, const Layer& anchor, TextPos at,
                                           std::string& error) override {
        std::string resolved = stage.resolver_.resolve(authored, anchor.path);
        if (!stage.resolver_.withinRoot(resolved))
            throw InputError(SourceLocation{anchor.path, at.line, at.column},
                             outsideRootMessage(authored, resolved, stage.resolver_.root()));
        if (auto it = layers.find(resolved); it != layers.end()) return it->second;
        std::error_code ec;
        std::string pkg, member;
        const bool plain = !splitPackagePath(resolved, pkg, member);
        if (!stage.resolver_.exists(resolved) || (plain && fs::is_directory(resolved, ec))) {
            error = fmt::format("{} not found", resolved);
            return nullptr;
        }
        std::shared_ptr<const Layer> layer = readLayer(resolved, stage.resolver_);
        stage.warnings_.insert(stage.warnings_.end(), layer->warnings.begin(), layer->warnings.end());
        layers[resolved] = layer;
        layers[layer->path] = layer;
        return layer;
    }

    std::string resolveAsset(const std::string& authored, const Layer& anchor) override {
        return stage.resolver_.resolve(authored, anchor.path);
    }

    static std::string variablesKey(const pcp::VariableMap& vars) {
        std::string key;
        for (const auto& [k, v] : vars) {
            std::string s;
            v.asString(s);
            key += k + "=" + s + ";" + v.typeLabel() + "\n";
        }
        return key;
    }

    const pcp::LayerStack* stackFor(const std::shared_ptr<const Layer>& layer,
                                    std::shared_ptr<const Layer> sessionLayer, const pcp::VariableMap* overrides) {
        // A layer stack is its root, session and composed expression variables (Pcp's
        // PcpLayerStackIdentifier with its expression variable source).
        pcp::VariableMap vars;
        if (const Value* v = layer->meta("expressionVariables"); v && v->dictionary())
            for (const auto& [k, x] : v->dictionary()->entries) vars[k] = x;
        if (overrides)
            for (const auto& [k, x] : *overrides) vars[k] = x;
        std::string key = layer->path + "\n" + (sessionLayer ? sessionLayer->path : "") + "\n" + variablesKey(vars);
        auto& slot = stacks[key];
        if (!slot) {
            auto opener = [this](const std::string& authored, const Layer& anchor, TextPos at, std::string& error) {
                return openLayer(authored, anchor, at, error);
            };
            slot = pcp::buildLayerStack(layer, sessionLayer, overrides, opener, stackOptions);
        }
        return slot.get();
    }

    const pcp::LayerStack* rootLayerStack() override { return root; }
    const pcp::LayerStack* layerStackFor(const std::shared_ptr<const Layer>& layer,
                                         const pcp::VariableMap& overrides) override {
        return stackFor(layer, nullptr, &overrides);
    }
    const pcp::PrimIndex* cachedIndex(const SdfPath& path) override {
        auto it = indexes.find(path);
        return it == indexes.end() ? nullptr : it->second.get();
    }

    std::shared_ptr<const pcp::PrimIndex> compute(const SdfPath& path) {
        auto index = std::make_shared<const pcp::PrimIndex>(pcp::computePrimIndex(path, inputs));
        indexes[path] = index;
        for (const auto& e : index->errors) stage.warnings_.push_back(formatDiagnostic(e.where, e.message));
        return index;
    }
};

Stage::Stage() = default;
Stage::~Stage() = default;

namespace {
void fillPrim(Prim& prim, const pcp::PrimIndex& index) {
    const pcp::Graph& g = index.graph;
    for (auto [n, i] : index.primStack) {
        const pcp::Node& node = g.nodes[n];
        const Layer* layer = node.layerStack->layers[i].get();
        prim.opinions.push_back({layer, layer->spec(node.path), node.path, n});
    }
    bool defSeen = false;
    for (auto& op : prim.opinions) {
        if (prim.typeName.empty() && !op.spec->typeName.empty() && op.spec->specType == SpecType::Prim)
            prim.typeName = op.spec->typeName;
        if (!defSeen && op.spec->specType == SpecType::Prim && op.spec->specifier != Specifier::Over) {
            prim.specifier = op.spec->specifier;
            defSeen = true;
        }
    }
    prim.propertyNames = pcp::primPropertyNames(index);
    prim.instance = g.instanceable;
}
}  // namespace

std::unique_ptr<Stage> Stage::open(const std::string& rootPath, const StageOptions& options) {
    auto stage = std::unique_ptr<Stage>(new Stage());
    stage->options_ = options;
    stage->composer_ = std::make_unique<Composer>(*stage);
    Composer& c = *stage->composer_;
    std::string path = fs::path(rootPath).lexically_normal().string();
    stage->resolver_.setRoots(options.assetRoots.empty()
                                  ? std::vector<std::string>{fs::absolute(path).parent_path().string()}
                                  : options.assetRoots,
                              options.allowOutsideRoot);
    stage->resolver_.setMemoryAssets(options.memoryAssets);
    std::error_code ec;
    if (options.memoryAssets ? !stage->resolver_.exists(path) : !fs::exists(path, ec) || fs::is_directory(path, ec))
        throw InputError(path, "cannot open layer: file not found");
    stage->rootLayer_ = readLayer(path, stage->resolver_);
    c.layers[path] = stage->rootLayer_;
    c.layers[stage->rootLayer_->path] = stage->rootLayer_;
    if (!options.sessionLayer.empty()) {
        std::string session = fs::path(options.sessionLayer).lexically_normal().string();
        if (!fs::exists(session, ec) || fs::is_directory(session, ec))
            throw InputError(session, "cannot open session layer: file not found");
        c.session = readLayer(session, stage->resolver_);
        c.layers[c.session->path] = c.session;
    }
    c.stackOptions.usd = options.usdMode;
    c.stackOptions.legacyRelocates = options.legacyRelocates;
    c.root = c.stackFor(stage->rootLayer_, c.session, nullptr);
    for (const auto& e : c.root->errors) stage->warnings_.push_back(formatDiagnostic(e.where, e.message));

    c.inputs.context = &c;
    c.inputs.variantFallbacks = options.variantFallbacks;
    c.inputs.variantSelections = options.variantSelections;
    c.inputs.includePayload = options.loadPayload;
    c.inputs.usd = options.usdMode;
    c.inputs.instancing = options.instancing;

    std::string up;
    if (const Value* v = stage->rootLayer_->meta("upAxis"); v && v->asString(up)) {
        if (up == "Y" || up == "Z")
            stage->upAxis_ = up;
        else
            stage->warnings_.push_back(fmt::format("{}: upAxis \"{}\" is not Y or Z; using Y", path, up));
    }
    double mpu;
    if (const Value* v = stage->rootLayer_->meta("metersPerUnit"); v && v->asDouble(mpu) && mpu > 0)
        stage->metersPerUnit_ = mpu;

    Prim root;
    root.path = SdfPath::absoluteRoot();
    root.specifier = Specifier::Def;
    root.index = c.compute(root.path);
    fillPrim(root, *root.index);
    stage->prims_.push_back(std::move(root));
    stage->index_[SdfPath::absoluteRoot()] = 0;
    stage->composeChildren(0);
    // An error reached through several prims (an ancestral arc) is reported once.
    std::vector<std::string> unique;
    std::set<std::string> seen;
    for (auto& w : stage->warnings_)
        if (seen.insert(w).second) unique.push_back(std::move(w));
    stage->warnings_ = std::move(unique);
    checkVariantSelections(*stage, options.variantSelections, path);
    return stage;
}

void Stage::composeChildren(int parentIdx) {
    std::vector<std::string> names;
    std::set<std::string> prohibited;
    pcp::primChildNames(*prims_[parentIdx].index, names, prohibited);
    prims_[parentIdx].prohibitedChildren.assign(prohibited.begin(), prohibited.end());
    for (const auto& name : names) {
        const SdfPath path = prims_[parentIdx].path.appendChild(name);
        if (path.depth() > kMaxPrimDepth)
            throw InputError(rootLayer_->path,
                             fmt::format("prim namespace deeper than {} levels at <{}>", kMaxPrimDepth, path.str()));
        auto index = composer_->compute(path);
        if (!index->hasSpecs() && !options_.keepPrimsWithoutSpecs) continue;  // a prim needs a spec
        const int idx = static_cast<int>(prims_.size());
        prims_.emplace_back();
        Prim& prim = prims_.back();
        prim.name = name;
        prim.path = path;
        prim.parent = parentIdx;
        prim.index = std::move(index);
        fillPrim(prim, *prim.index);
        prim.abstract = prims_[parentIdx].abstract || prim.specifier == Specifier::Class;
        index_[path] = idx;
        prims_[parentIdx].children.push_back(idx);
        composeChildren(idx);
    }
}

}  // namespace heliograph::usd
