// Relocates of a layer stack, after OpenUSD's Pcp_ComputeRelocationsForLayerStack
// (pxr/usd/pcp/layerStack.cpp): collect each layer's relocates (layer metadata, or else the
// legacy prim metadata), strongest layer first for a source; drop entries that are invalid on
// their own or that conflict with others; then follow ancestral relocates back to each target's
// original source. An empty target relocates a prim to nowhere (deletes it).
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "formats/usd/pcp_layer_stack.h"
#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
struct Entry {
    SdfPath target;
    SourceLocation where;
    SdfPath origin;  // computed source origin
    bool originDone = false;
};

std::string locationText(const SourceLocation& w) {
    return w.line > 0 ? fmt::format("{}:{}:{}", w.file, w.line, w.column) : w.file;
}

std::string invalidReason(const SdfPath& source, const SdfPath& target) {
    auto check = [](const SdfPath& p) -> std::string {
        if (!p.isAbsolute()) return "Relocates must use absolute paths.";
        if (p.hasVariantSelection()) return "Relocates cannot have any variant selections.";
        if (p.isPropertyPath() || p.isAbsoluteRoot()) return "Only prims can be relocated.";
        return {};
    };
    if (auto why = check(source); !why.empty()) return why;
    if (isRootPrimPath(source)) return "Root prims cannot be relocated.";
    if (target.empty()) return {};  // relocated to nowhere
    if (auto why = check(target); !why.empty()) return why;
    // A target may be a root prim (OpenUSD 24.03 moves prims out to new root prims).
    if (source == target) return "The target of a relocate cannot be the same as its source.";
    if (target.hasPrefix(source)) return "The target of a relocate cannot be a descendant of its source.";
    if (source.hasPrefix(target)) return "The target of a relocate cannot be an ancestor of its source.";
    return {};
}

class RelocatesWorkspace {
public:
    RelocatesWorkspace(LayerStack& stack, const LayerStackOptions& options) : stack_(stack), options_(options) {}

    void run() {
        for (const auto& layer : stack_.layers) collectLayer(*layer);
        removeConflicts();
        for (auto& [source, entry] : entries_) computeOrigin(source, entry);
        if (options_.legacyRelocates && !options_.usd) conformLegacy();
        fill();
    }

private:
    void collect(const Layer& layer, const SdfPath& owner, const Value& value, TextPos at) {
        SourceLocation where{layer.path, at.line, at.column};
        for (auto [source, target] : relocatesPairs(value)) {
            source = source.makeAbsolute(owner);
            if (!target.empty()) target = target.makeAbsolute(owner);
            std::string why = invalidReason(source, target);
            if (!why.empty()) {
                stack_.errors.push_back({where, fmt::format("invalid relocate from <{}> to <{}>: {} It is ignored.",
                                                            source.str(), target.str(), why)});
                continue;
            }
            entries_.try_emplace(source, Entry{target, where, {}, false});  // a stronger layer's entry stays
        }
    }

    void collectLayer(const Layer& layer) {
        if (const Value* v = layer.meta("layerRelocates")) {
            auto pos = layer.metadataPos.find("layerRelocates");
            collect(layer, SdfPath::absoluteRoot(), *v, pos == layer.metadataPos.end() ? TextPos{} : pos->second);
            return;  // layer relocates usurp prim relocates
        }
        if (options_.usd) return;
        for (const auto& [path, spec] : layer.specs) {
            if (spec.specType != SpecType::Prim) continue;
            if (const Value* v = spec.field("relocates")) {
                auto pos = spec.fieldPos.find("relocates");
                collect(layer, path, *v, pos == spec.fieldPos.end() ? spec.pos : pos->second);
            }
        }
    }

    void conflict(const SdfPath& source, const Entry& e, const SdfPath& otherSource, const Entry& other,
                  const char* reason) {
        drop_.insert(source);
        stack_.errors.push_back(
            {e.where, fmt::format("relocation from <{}> to <{}> conflicts with the relocation from <{}> to <{}> ({}) "
                                  "and is ignored: {}",
                                  source.str(), e.target.str(), otherSource.str(), other.target.str(),
                                  locationText(other.where), reason)});
    }

    void removeConflicts() {
        std::map<SdfPath, std::vector<SdfPath>> byTarget;
        for (const auto& [source, e] : entries_)
            if (!e.target.empty()) byTarget[e.target].push_back(source);
        for (const auto& [target, sources] : byTarget) {
            if (sources.size() < 2) continue;
            std::string list;
            for (const auto& s : sources) {
                list += (list.empty() ? "" : ", ") + fmt::format("<{}>", s.str());
                drop_.insert(s);
            }
            stack_.errors.push_back({entries_.at(sources.front()).where,
                                     fmt::format("<{}> is the target of relocations from {}; all of them are ignored",
                                                 target.str(), list)});
        }
        if (!options_.legacyRelocates || options_.usd) {
            for (const auto& [source, e] : entries_) {
                if (auto it = entries_.find(e.target); !e.target.empty() && it != entries_.end()) {
                    conflict(
                        source, e, it->first, it->second,
                        "The target of a relocate cannot be the source of another relocate in the same layer stack.");
                    conflict(
                        it->first, it->second, source, e,
                        "The source of a relocate cannot be the target of another relocate in the same layer stack.");
                }
                for (SdfPath p = parentPath(e.target);
                     !e.target.empty() && !p.empty() && !isRootPrimPath(p) && !p.isAbsoluteRoot(); p = parentPath(p))
                    if (auto it = entries_.find(p); it != entries_.end())
                        conflict(source, e, it->first, it->second,
                                 "The target of a relocate cannot be a descendant of the source of another relocate.");
                for (SdfPath p = parentPath(source); !p.empty() && !isRootPrimPath(p) && !p.isAbsoluteRoot();
                     p = parentPath(p))
                    if (auto it = entries_.find(p); it != entries_.end())
                        conflict(source, e, it->first, it->second,
                                 "The source of a relocate cannot be a descendant of the source of another relocate.");
            }
        }
        for (const auto& s : drop_) entries_.erase(s);
        for (const auto& [source, e] : entries_)
            if (!e.target.empty()) targetToSource_[e.target] = source;
    }

    // The prim a relocate's target really shows: its source with ancestral relocates undone.
    void computeOrigin(const SdfPath& source, Entry& e) {
        if (e.originDone) return;
        e.originDone = true;
        e.origin = source;
        for (SdfPath p = source; !p.empty() && !p.isAbsoluteRoot(); p = parentPath(p)) {
            auto it = targetToSource_.find(p);
            if (it == targetToSource_.end()) continue;
            Entry& ancestor = entries_.at(it->second);
            computeOrigin(it->second, ancestor);
            e.origin = e.origin.replacePrefix(ancestor.target, ancestor.origin);
            break;
        }
    }

    // Legacy sources written as unrelocated paths are moved to the "most relocated" path.
    void conformLegacy() {
        std::vector<std::pair<SdfPath, SdfPath>> moves;
        for (const auto& [source, e] : entries_) {
            SdfPath originParent = parentPath(e.origin);
            const std::pair<const SdfPath, Entry>* best = nullptr;
            int bestCount = 0;
            for (const auto& other : entries_) {
                int c = elementCount(other.second.origin);
                if (c > bestCount && originParent.hasPrefix(other.second.origin)) best = &other, bestCount = c;
            }
            if (!best || best->second.target.empty()) continue;
            SdfPath relocated = e.origin.replacePrefix(best->second.origin, best->second.target);
            if (relocated != source) moves.emplace_back(source, relocated);
        }
        for (const auto& [from, to] : moves) {
            Entry e = entries_.at(from);
            entries_.erase(from);
            entries_.try_emplace(to, e);
        }
    }

    void fill() {
        for (const auto& [source, e] : entries_) {
            stack_.incrementalSourceToTarget[source] = e.target;
            stack_.relocatesSourceToTarget[e.origin] = e.target;
            if (e.target.empty()) continue;
            auto [it, inserted] = stack_.incrementalTargetToSource.emplace(e.target, source);
            if (!inserted && source.str() > it->second.str()) it->second = source;
            stack_.relocatesTargetToSource.emplace(e.target, e.origin);
        }
    }

    LayerStack& stack_;
    const LayerStackOptions& options_;
    std::map<SdfPath, Entry> entries_;
    std::map<SdfPath, SdfPath> targetToSource_;
    std::set<SdfPath> drop_;
};
}  // namespace

void computeRelocates(LayerStack& stack, const LayerStackOptions& options) { RelocatesWorkspace(stack, options).run(); }

}  // namespace heliograph::usd::pcp
