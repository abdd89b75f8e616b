#include "formats/usd/mtlx_layer.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <pugixml.hpp>
#include <set>

#include "formats/usd/mtlx_specs.h"
#include "formats/usd/mtlx_types.h"
#include "pipeline/core/error.h"

namespace heliograph::usd {

namespace {
using mtlx::usdName;

const SdfPath kRootPath("/MaterialX");
const SdfPath kMaterialsPath("/MaterialX/Materials");
const SdfPath kShadersPath("/MaterialX/Shaders");
const SdfPath kNodeGraphsPath("/MaterialX/NodeGraphs");

bool isShaderType(std::string_view t) {
    return t == "surfaceshader" || t == "displacementshader" || t == "volumeshader" || t == "lightshader";
}
// The UsdShade render-context output a shader type drives ("surfaceshader" -> "surface").
std::string terminalOf(std::string_view t) { return std::string(t.substr(0, t.size() - 6)); }

// Top-level elements that declare rather than instance (no node comes from them).
bool isDeclaration(std::string_view e) {
    return e == "nodedef" || e == "implementation" || e == "typedef" || e == "unitdef" || e == "unittypedef" ||
           e == "targetdef" || e == "attributedef" || e == "geompropdef" || e == "backdrop" || e == "token" ||
           e == "output";
}
// What a document may hold that this layer does not present (a warning names each).
bool isUnpresented(std::string_view e) {
    return e == "look" || e == "lookgroup" || e == "collection" || e == "geominfo" || e == "variantset" ||
           e == "propertyset" || e == "propertysetassign" || e == "materialassign" || e == "xi:include";
}

std::string attr(pugi::xml_node n, const char* name) { return n.attribute(name).as_string(); }

// The element's own attribute or the nearest ancestor's (MaterialX's "active" colorspace and
// fileprefix).
std::string inherited(pugi::xml_node n, const char* name) {
    for (; n; n = n.parent())
        if (pugi::xml_attribute a = n.attribute(name)) return a.as_string();
    return {};
}

bool isAbsolutePath(const std::string& p) { return !p.empty() && (p[0] == '/' || p.find("://") != std::string::npos); }

struct Scope {
    SdfPath path;          // where the nodes an input may name live
    pugi::xml_node graph;  // the enclosing <nodegraph>, or none (document level)
    SdfPath material;      // the material a shader's inputs belong to, or empty
};

class Reader {
public:
    Reader(std::string_view xml, const std::string& id) : xml_(xml), layer_(std::make_shared<Layer>()), w_(*layer_) {
        layer_->path = id;
        lineStarts_.push_back(0);
        for (std::size_t i = 0; i < xml.size(); ++i)
            if (xml[i] == '\n') lineStarts_.push_back(i + 1);
    }

    std::shared_ptr<Layer> run() {
        pugi::xml_parse_result r =
            doc_.load_buffer(xml_.data(), xml_.size(), pugi::parse_default & ~pugi::parse_eol, pugi::encoding_auto);
        if (!r) {
            TextPos at = posAt(std::size_t(std::max<std::ptrdiff_t>(r.offset, 0)));
            throw InputError(SourceLocation{layer_->path, at.line, at.column},
                             fmt::format("not a MaterialX document: {}", r.description()));
        }
        pugi::xml_node root = doc_.document_element();
        if (std::string_view(root.name()) != "materialx")
            throw InputError(
                SourceLocation{layer_->path, pos(root).line, pos(root).column},
                fmt::format("not a MaterialX document: the root element is <{}>, not <materialx>", root.name()));
        docColorSpace_ = attr(root, "colorspace");
        authorLayerMetadata(root);
        indexTopLevel(root);
        w_.prim(kRootPath, "", pos(root));
        for (auto& [name, node] : topNodes_)
            if (!isShaderType(attr(node, "type")) && attr(node, "type") != "material") authorGraphlessNode(node);
        for (auto& [name, graph] : graphs_) authorNodeGraph(graph);
        for (auto& [name, node] : topNodes_)
            if (isShaderType(attr(node, "type"))) authorShaderDefinition(node);
        for (auto& [name, node] : topNodes_)
            if (attr(node, "type") == "material") authorMaterial(node);
        return layer_;
    }

private:
    TextPos posAt(std::size_t offset) const {
        auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
        std::size_t line = std::size_t(it - lineStarts_.begin());
        return {int(line), int(offset - lineStarts_[line - 1] + 1)};
    }
    TextPos pos(pugi::xml_node n) const { return posAt(std::size_t(std::max<std::ptrdiff_t>(n.offset_debug(), 0))); }

    void warn(pugi::xml_node n, const std::string& message) {
        TextPos at = pos(n);
        layer_->warnings.push_back(formatDiagnostic(SourceLocation{layer_->path, at.line, at.column}, message));
    }
    [[noreturn]] void fail(pugi::xml_node n, const std::string& message) {
        TextPos at = pos(n);
        throw InputError(SourceLocation{layer_->path, at.line, at.column}, message);
    }

    void authorLayerMetadata(pugi::xml_node root) {
        if (!docColorSpace_.empty()) {
            auto d = std::make_shared<Dictionary>();
            d->entries["colorSpace"] = Value(docColorSpace_);
            layer_->metadata["customLayerData"] = Value(std::shared_ptr<const Dictionary>(std::move(d)));
        }
        if (std::string cms = attr(root, "cms"); !cms.empty())
            layer_->metadata["colorManagementSystem"] = Value(Token{cms});
    }

    // Names must be unique among siblings (MaterialX refuses the document otherwise), also once
    // made into USD names.
    void claim(std::set<std::string>& names, pugi::xml_node n, const std::string& usd) {
        if (!names.insert(usd).second)
            fail(n, fmt::format("duplicate MaterialX element name '{}' (as USD: '{}')", attr(n, "name"), usd));
    }

    void indexTopLevel(pugi::xml_node root) {
        std::set<std::string> names;
        for (pugi::xml_node e : root.children()) {
            if (e.type() != pugi::node_element) continue;
            std::string_view cat = e.name();
            if (isDeclaration(cat)) continue;
            if (isUnpresented(cat)) {
                warn(e, fmt::format("MaterialX <{}> '{}' is not supported; ignored", cat, attr(e, "name")));
                continue;
            }
            if (attr(e, "name").empty()) {
                warn(e, fmt::format("MaterialX <{}> without a name; ignored", cat));
                continue;
            }
            const std::string name = usdName(attr(e, "name"));
            if (cat == "nodegraph") {
                claim(names, e, name);
                if (!attr(e, "nodedef").empty())
                    warn(e, fmt::format("nodegraph '{}' implements nodedef '{}' (a custom node), which is not "
                                        "supported; ignored",
                                        attr(e, "name"), attr(e, "nodedef")));
                else
                    graphs_[name] = e;
            } else if (cat == "material" && e.child("shaderref")) {
                warn(e, fmt::format("material '{}' uses <shaderref> (MaterialX 1.37); not supported, ignored",
                                    attr(e, "name")));
            } else if (attr(e, "type").empty()) {
                warn(e, fmt::format("MaterialX <{}> '{}' has no type; ignored", cat, attr(e, "name")));
            } else {
                claim(names, e, name);
                topNodes_[name] = e;
            }
        }
    }

    std::string nodeDefOf(pugi::xml_node node) {
        if (std::string nd = attr(node, "nodedef"); !nd.empty()) return nd;
        std::string_view cat = node.name();
        const char* operand = cat == "convert" || cat == "swizzle" || cat == "extract" || cat == "separate2" ||
                                      cat == "separate3" || cat == "separate4"
                                  ? "in"
                              : cat == "mix" ? "mix"
                                             : "in2";
        std::string operandType;
        for (pugi::xml_node in : node.children("input"))
            if (attr(in, "name") == operand) operandType = attr(in, "type");
        return mtlx::nodeDefName(cat, attr(node, "type"), operandType);
    }

    // The output of `upstream` an input connects to: the named one of a multi-output node.
    static std::string outputOf(pugi::xml_node upstream, const std::string& requested, std::string* type) {
        bool multi = false;
        for (pugi::xml_node o : upstream.children("output")) {
            multi = true;
            if (requested.empty() || attr(o, "name") == requested) {
                if (type) *type = attr(o, "type");
                return usdName(attr(o, "name"));
            }
        }
        if (type) *type = multi ? std::string() : attr(upstream, "type");
        return "out";
    }

    pugi::xml_node findNode(const Scope& scope, const std::string& name) {
        if (scope.graph) {
            for (pugi::xml_node e : scope.graph.children())
                if (e.type() == pugi::node_element && attr(e, "name") == name &&
                    std::string_view(e.name()) != "input" && std::string_view(e.name()) != "output")
                    return e;
            return {};
        }
        auto it = topNodes_.find(usdName(name));
        return it == topNodes_.end() ? pugi::xml_node() : it->second;
    }

    // A reference to a shared node graph (or the graphless nodes) from inside a material, so
    // the connection stays inside the material when it is referenced (UsdShade encapsulation).
    SdfPath graphInMaterial(const SdfPath& material, const std::string& graph, TextPos at) {
        const bool graphless = graph.empty();
        SdfPath p = material.appendChild(graphless ? "NodeGraphs" : graph);
        if (!w_.hasPrim(p)) {
            w_.prim(p, graphless ? "" : "NodeGraph", at);
            w_.referenceInternal(p, graphless ? kNodeGraphsPath : kNodeGraphsPath.appendChild(graph), at);
        }
        return p;
    }

    // Where input `in` takes its value from, if connected; `type` gets the source's type.
    std::optional<SdfPath> sourceOf(pugi::xml_node in, const Scope& scope, std::string* type) {
        const std::string nodeName = attr(in, "nodename"), graphName = attr(in, "nodegraph");
        const std::string iface = attr(in, "interfacename"), output = attr(in, "output");
        const std::string owner = attr(in.parent(), "name");
        if (!nodeName.empty()) {
            pugi::xml_node up = findNode(scope, nodeName);
            if (!up) {
                warn(in, fmt::format("input '{}' of '{}' names node '{}', which is not there; left unconnected",
                                     attr(in, "name"), owner, nodeName));
                return std::nullopt;
            }
            SdfPath base = scope.material.empty() ? scope.path : graphInMaterial(scope.material, "", pos(in));
            return base.appendChild(usdName(nodeName)).appendProperty("outputs:" + outputOf(up, output, type));
        }
        if (!graphName.empty()) {
            auto g = graphs_.find(usdName(graphName));
            if (g == graphs_.end()) {
                warn(in, fmt::format("input '{}' of '{}' names node graph '{}', which is not there; left unconnected",
                                     attr(in, "name"), owner, graphName));
                return std::nullopt;
            }
            if (scope.material.empty()) {
                warn(in, fmt::format("input '{}' of '{}' connects to node graph '{}' from inside a node graph, which "
                                     "is not supported; left unconnected",
                                     attr(in, "name"), owner, graphName));
                return std::nullopt;
            }
            std::string out;
            for (pugi::xml_node o : g->second.children("output"))
                if (output.empty() || attr(o, "name") == output) {
                    out = attr(o, "name");
                    if (type) *type = attr(o, "type");
                    break;
                }
            if (out.empty()) {
                warn(in, fmt::format("input '{}' of '{}': node graph '{}' has no output '{}'; left unconnected",
                                     attr(in, "name"), owner, graphName, output));
                return std::nullopt;
            }
            return graphInMaterial(scope.material, g->first, pos(in)).appendProperty("outputs:" + usdName(out));
        }
        if (!iface.empty() && scope.graph) {
            for (pugi::xml_node gi : scope.graph.children("input"))
                if (attr(gi, "name") == iface) {
                    if (type) *type = attr(gi, "type");
                    return scope.path.appendProperty("inputs:" + usdName(iface));
                }
            warn(in, fmt::format("input '{}' of '{}' names interface input '{}', which the node graph does not "
                                 "declare; left unconnected",
                                 attr(in, "name"), owner, iface));
        }
        return std::nullopt;
    }

    // The value of a value element (input), with its colour space as OpenUSD records it.
    void authorValue(pugi::xml_node in, const SdfPath& prim, const std::string& name) {
        const std::string type = attr(in, "type");
        Spec& a = w_.attribute(prim, name, mtlx::usdTypeName(type), pos(in));
        if (pugi::xml_attribute v = in.attribute("value")) {
            std::string text = v.as_string();
            if (type == "filename" && !text.empty() && !isAbsolutePath(text)) text = inherited(in, "fileprefix") + text;
            if (auto value = mtlx::parseValue(type, text)) {
                a.fields["default"] = std::move(*value);
                a.fieldPos["default"] = pos(in);
            } else {
                warn(in, fmt::format("input '{}' of '{}': value \"{}\" is not a {}; left unauthored", attr(in, "name"),
                                     attr(in.parent(), "name"), text, type));
            }
        }
        if (type == "filename" || type == "color3" || type == "color4") {
            std::string cs = inherited(in, "colorspace");
            if (!cs.empty() && cs != docColorSpace_) a.fields["colorSpace"] = Value(Token{cs});
        }
    }

    // A 1.38 `channels` selection between `source` and the input: a swizzle node beside `prim`.
    std::optional<SdfPath> swizzled(pugi::xml_node in, const SdfPath& prim, const SdfPath& source,
                                    const std::string& sourceType) {
        const std::string channels = attr(in, "channels"), type = attr(in, "type");
        if (sourceType.empty()) {
            warn(in, fmt::format("input '{}' of '{}' selects channels \"{}\" of an output of unknown type; "
                                 "left unconnected",
                                 attr(in, "name"), attr(in.parent(), "name"), channels));
            return std::nullopt;
        }
        SdfPath node = prim.parent().appendChild(prim.name() + "_" + usdName(attr(in, "name")) + "_channels");
        w_.prim(node, "Shader", pos(in));
        Spec& id = w_.attribute(node, "info:id", "token", pos(in));
        id.fields["default"] = Value(Token{mtlx::nodeDefName("swizzle", type, sourceType)});
        id.fields["variability"] = Value(Token{"uniform"});
        w_.connect(node, "inputs:in", mtlx::usdTypeName(sourceType), source, pos(in));
        w_.attribute(node, "inputs:channels", "string", pos(in)).fields["default"] = Value(channels);
        w_.attribute(node, "outputs:out", mtlx::usdTypeName(type), pos(in));
        return node.appendProperty("outputs:out");
    }

    void authorInput(pugi::xml_node in, const SdfPath& prim, const Scope& scope) {
        const std::string name = "inputs:" + usdName(attr(in, "name"));
        const std::string type = attr(in, "type");
        if (attr(in, "name").empty() || type.empty()) {
            warn(in, fmt::format("an input of '{}' has no name or type; ignored", attr(in.parent(), "name")));
            return;
        }
        std::string sourceType;
        std::optional<SdfPath> source = sourceOf(in, scope, &sourceType);
        if (source && !attr(in, "channels").empty()) source = swizzled(in, prim, *source, sourceType);
        if (source) {
            w_.connect(prim, name, mtlx::usdTypeName(type), *source, pos(in));
            if (!in.attribute("value")) return;
        }
        if (!scope.material.empty() && !source && in.attribute("value")) {
            // A shader's authored value lives on the material's interface (usdMtlx), so a
            // stronger layer can override it there.
            authorValue(in, scope.material, name);
            w_.connect(prim, name, mtlx::usdTypeName(type), scope.material.appendProperty(name), pos(in));
            return;
        }
        authorValue(in, prim, name);
    }

    void authorOutputs(pugi::xml_node node, const SdfPath& prim) {
        bool any = false;
        for (pugi::xml_node o : node.children("output")) {
            any = true;
            w_.attribute(prim, "outputs:" + usdName(attr(o, "name")), mtlx::usdTypeName(attr(o, "type")), pos(o));
        }
        if (!any) w_.attribute(prim, "outputs:out", mtlx::usdTypeName(attr(node, "type")), pos(node));
    }

    void authorNode(pugi::xml_node node, const Scope& scope) {
        const SdfPath prim = scope.path.appendChild(usdName(attr(node, "name")));
        w_.prim(prim, "Shader", pos(node));
        Spec& id = w_.attribute(prim, "info:id", "token", pos(node));
        id.fields["default"] = Value(Token{nodeDefOf(node)});
        id.fields["variability"] = Value(Token{"uniform"});
        for (pugi::xml_node in : node.children("input")) authorInput(in, prim, scope);
        authorOutputs(node, prim);
    }

    void authorGraphlessNode(pugi::xml_node node) {
        w_.prim(kNodeGraphsPath, "", pos(node));
        authorNode(node, Scope{kNodeGraphsPath, {}, {}});
    }

    void authorNodeGraph(pugi::xml_node graph) {
        w_.prim(kNodeGraphsPath, "", pos(graph));
        const SdfPath path = kNodeGraphsPath.appendChild(usdName(attr(graph, "name")));
        w_.prim(path, "NodeGraph", pos(graph));
        const Scope scope{path, graph, {}};
        std::set<std::string> names;
        for (pugi::xml_node e : graph.children()) {
            if (e.type() != pugi::node_element) continue;
            std::string_view cat = e.name();
            if (cat == "input") {
                authorValue(e, path, "inputs:" + usdName(attr(e, "name")));
            } else if (cat == "output") {
                claim(names, e, "outputs:" + usdName(attr(e, "name")));
            } else if (!isDeclaration(cat) && !attr(e, "name").empty()) {
                claim(names, e, usdName(attr(e, "name")));
                if (attr(e, "type").empty())
                    warn(e, fmt::format("node '{}' has no type; ignored", attr(e, "name")));
                else
                    authorNode(e, scope);
            }
        }
        for (pugi::xml_node o : graph.children("output")) {
            const std::string name = "outputs:" + usdName(attr(o, "name"));
            const std::string type = mtlx::usdTypeName(attr(o, "type"));
            std::string sourceType;
            if (auto source = sourceOf(o, scope, &sourceType))
                w_.connect(path, name, type, *source, pos(o));
            else
                w_.attribute(path, name, type, pos(o));
        }
    }

    void authorShaderDefinition(pugi::xml_node node) {
        w_.prim(kShadersPath, "", pos(node));
        const SdfPath prim = kShadersPath.appendChild(usdName(attr(node, "name")));
        w_.prim(prim, "Shader", pos(node));
        Spec& id = w_.attribute(prim, "info:id", "token", pos(node));
        id.fields["default"] = Value(Token{nodeDefOf(node)});
        id.fields["variability"] = Value(Token{"uniform"});
        w_.attribute(prim, "outputs:" + terminalOf(attr(node, "type")), "token", pos(node));
    }

    void authorMaterial(pugi::xml_node node) {
        w_.prim(kMaterialsPath, "", pos(node));
        const SdfPath material = kMaterialsPath.appendChild(usdName(attr(node, "name")));
        w_.prim(material, "Material", pos(node));
        for (pugi::xml_node in : node.children("input")) {
            const std::string type = attr(in, "type");
            if (!isShaderType(type)) continue;
            const std::string shaderName = attr(in, "nodename");
            auto it = topNodes_.find(usdName(shaderName));
            if (shaderName.empty() || it == topNodes_.end() || !isShaderType(attr(it->second, "type"))) {
                warn(in, fmt::format("material '{}': {} input names no shader node ('{}'); left unconnected",
                                     attr(node, "name"), type, shaderName));
                continue;
            }
            const SdfPath shader = material.appendChild(it->first);
            w_.prim(shader, "Shader", pos(it->second));
            w_.referenceInternal(shader, kShadersPath.appendChild(it->first), pos(in));
            const Scope scope{material, {}, material};
            for (pugi::xml_node si : it->second.children("input")) authorInput(si, shader, scope);
            const std::string terminal = terminalOf(type);
            w_.connect(material, "outputs:mtlx:" + terminal, "token", shader.appendProperty("outputs:" + terminal),
                       pos(in));
        }
    }

    std::string_view xml_;
    std::shared_ptr<Layer> layer_;
    SpecWriter w_;
    std::vector<std::size_t> lineStarts_;
    pugi::xml_document doc_;
    std::string docColorSpace_;
    std::map<std::string, pugi::xml_node> topNodes_;  // by USD name
    std::map<std::string, pugi::xml_node> graphs_;
};
}  // namespace

bool isMtlxIdentifier(const std::string& id) {
    std::string s = id;
    if (!s.empty() && s.back() == ']') s.pop_back();
    if (s.size() < 5) return false;
    std::string ext = s.substr(s.size() - 5);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".mtlx";
}

std::shared_ptr<Layer> readMtlxLayer(std::string_view xml, const std::string& identifier) {
    return Reader(xml, identifier).run();
}

}  // namespace heliograph::usd
