#include "tests/formats/usd/pcp_museum.h"

#include <fmt/format.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "formats/usd/pcp_prim_index.h"

namespace heliograph::test {

namespace fs = std::filesystem;

namespace {
std::vector<std::string> pythonList(const std::string& line) {
    std::vector<std::string> out;
    static const std::regex item("'([^']*)'");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), item); it != std::sregex_iterator(); ++it)
        out.push_back((*it)[1]);
    return out;
}

std::string trim(const std::string& s) {
    auto b = s.find_first_not_of(" \t\r");
    auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
}  // namespace

MuseumResults readMuseumBaseline(const fs::path& file) {
    std::ifstream in(file);
    MuseumResults r;
    std::string line, section;
    MuseumPrim* prim = nullptr;
    std::string property;  // the property path a property section's lines are about
    static const std::regex loading("^Loading @(.*)@$"), session("^Loading session @(.*)@$");
    static const std::regex composing("^Results for composing <(.*)>$"), vsel("^\\s*\\{(.*) = (.*)\\}$");
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, session)) {
            r.sessionLayer = m[1];
        } else if (std::regex_match(line, m, loading)) {
            r.rootLayer = m[1];
        } else if (std::regex_match(line, m, composing)) {
            r.prims.push_back({m[1], {}, {}, {}, {}, {}, {}, {}, {}});
            prim = &r.prims.back();
            section.clear();
        } else if (prim && !line.empty() && line[0] == '/' && line.back() == ':') {
            property = line.substr(0, line.size() - 1);
        } else if (line.rfind("----", 0) == 0) {
            prim = nullptr;
            section.clear();
        } else if (!line.empty() && line[0] != ' ' && line.back() == ':' && line.find('/') == std::string::npos) {
            section = line.substr(0, line.size() - 1);
        } else if (prim && !trim(line).empty()) {
            if (section == "Prim Stack") {
                std::string t = trim(line);
                auto sp = t.find(' ');
                prim->primStack.emplace_back(t.substr(0, sp), trim(t.substr(sp)));
            } else if (section == "Variant Selections" && std::regex_match(line, m, vsel)) {
                prim->variantSelections[m[1]] = m[2];
            } else if (section == "Child names") {
                prim->childNames = pythonList(line);
            } else if (section == "Prohibited child names") {
                prim->prohibitedChildNames = pythonList(line);
            } else if (section == "Property names") {
                prim->propertyNames = pythonList(line);
            } else if (section == "Property stacks") {
                std::string t = trim(line);
                auto sp = t.find(' ');
                prim->propertyStacks[property].emplace_back(t.substr(0, sp), trim(t.substr(sp)));
            } else if (section == "Relationship targets") {
                prim->relationshipTargets[property].push_back(trim(line));
            } else if (section == "Attribute connections") {
                prim->attributeConnections[property].push_back(trim(line));
            }
        }
    }
    return r;
}

namespace {
void describePrim(const usd::Stage& stage, const usd::Prim& prim, const fs::path& rootDir, MuseumResults& out) {
    MuseumPrim p;
    p.path = prim.path.str();
    for (const auto& op : prim.opinions)
        p.primStack.emplace_back(fs::path(op.layer->path).lexically_relative(rootDir).generic_string(), op.path.str());
    // The first selection per set in a strength-order walk of the index's nodes.
    for (const auto& node : prim.index->graph.nodes) {
        const std::string& s = node.path.str();
        if (s.empty() || s.back() != '}') continue;
        auto open = s.rfind('{');
        std::string body = s.substr(open + 1, s.size() - open - 2);
        auto eq = body.find('=');
        p.variantSelections.try_emplace(body.substr(0, eq), body.substr(eq + 1));
    }
    std::vector<std::string> names;
    std::set<std::string> prohibited;
    usd::pcp::primChildNames(*prim.index, names, prohibited);
    p.childNames = names;
    p.prohibitedChildNames.assign(prohibited.begin(), prohibited.end());
    p.propertyNames = prim.propertyNames;
    for (const auto& name : prim.propertyNames) {
        const std::string propPath = prim.path.appendProperty(name).str();
        auto stack = stage.propertyStack(prim, name);
        if (stack.empty()) continue;
        for (const auto& op : stack)
            p.propertyStacks[propPath].emplace_back(
                fs::path(op.layer->path).lexically_relative(rootDir).generic_string(), op.path.str());
        const bool relationship = stack.front().spec->specType == usd::SpecType::Relationship;
        for (const auto& t : relationship ? stage.relationshipTargets(prim, name) : stage.connections(prim, name))
            (relationship ? p.relationshipTargets : p.attributeConnections)[propPath].push_back(t.str());
    }
    out.prims.push_back(std::move(p));
    for (int c : prim.children) describePrim(stage, stage.prims()[c], rootDir, out);
}
}  // namespace

MuseumResults describeForMuseum(const usd::Stage& stage) {
    MuseumResults out;
    const fs::path rootDir = fs::path(stage.rootLayer().path).parent_path();
    for (int c : stage.pseudoRoot().children) describePrim(stage, stage.prims()[c], rootDir, out);
    return out;
}

namespace {
std::string list(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", '" : "'") + v[i] + "'";
    return s + "]";
}
std::string stack(const std::vector<std::pair<std::string, std::string>>& v) {
    std::string s;
    for (auto& [l, p] : v) s += fmt::format("\n    {:<20} {}", l, p);
    return s;
}
std::string targets(const std::vector<std::string>& v) {
    std::string s;
    for (auto& t : v) s += "\n    " + t;
    return s;
}

// The first property whose entry differs, missing or extra included.
template <class Map, class Print>
std::string propertyDifference(const Map& expected, const Map& actual, const char* what, Print print) {
    for (const auto& [path, e] : expected) {
        auto it = actual.find(path);
        if (it == actual.end()) return fmt::format("<{}> {}: expected{}\ncomposed none", path, what, print(e));
        if (it->second != e) return fmt::format("<{}> {}: expected{}\ncomposed{}", path, what, print(e), print(it->second));
    }
    for (const auto& [path, a] : actual)
        if (!expected.count(path)) return fmt::format("<{}> {}: expected none, composed{}", path, what, print(a));
    return {};
}
}  // namespace

std::string firstDifference(const MuseumResults& expected, const MuseumResults& actual, bool properties) {
    const std::size_t n = std::max(expected.prims.size(), actual.prims.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (i >= expected.prims.size()) return fmt::format("extra prim <{}>", actual.prims[i].path);
        if (i >= actual.prims.size()) return fmt::format("missing prim <{}>", expected.prims[i].path);
        const MuseumPrim& e = expected.prims[i];
        const MuseumPrim& a = actual.prims[i];
        if (e.path != a.path) return fmt::format("prim #{}: expected <{}>, composed <{}>", i, e.path, a.path);
        if (e.primStack != a.primStack)
            return fmt::format("<{}> prim stack: expected{}\ncomposed{}", e.path, stack(e.primStack),
                               stack(a.primStack));
        if (e.childNames != a.childNames)
            return fmt::format("<{}> child names: expected {}, composed {}", e.path, list(e.childNames),
                               list(a.childNames));
        if (e.prohibitedChildNames != a.prohibitedChildNames)
            return fmt::format("<{}> prohibited child names: expected {}, composed {}", e.path,
                               list(e.prohibitedChildNames), list(a.prohibitedChildNames));
        if (e.propertyNames != a.propertyNames)
            return fmt::format("<{}> property names: expected {}, composed {}", e.path, list(e.propertyNames),
                               list(a.propertyNames));
        if (e.variantSelections != a.variantSelections)
            return fmt::format("<{}> variant selections differ ({} expected, {} composed)", e.path,
                               e.variantSelections.size(), a.variantSelections.size());
        if (!properties) continue;
        if (std::string d = propertyDifference(e.propertyStacks, a.propertyStacks, "property stack", stack); !d.empty())
            return d;
        if (std::string d = propertyDifference(e.relationshipTargets, a.relationshipTargets, "targets", targets);
            !d.empty())
            return d;
        if (std::string d = propertyDifference(e.attributeConnections, a.attributeConnections, "connections", targets);
            !d.empty())
            return d;
    }
    return {};
}

std::string formatMuseumResults(const MuseumResults& r) {
    std::ostringstream o;
    for (const auto& p : r.prims) {
        o << "------------------------------------------------------------------------\n"
          << "Results for composing <" << p.path << ">\n\nPrim Stack:" << stack(p.primStack) << "\n";
        if (!p.variantSelections.empty()) {
            o << "\nVariant Selections:\n";
            for (auto& [k, v] : p.variantSelections) o << "    {" << k << " = " << v << "}\n";
        }
        if (!p.childNames.empty()) o << "\nChild names:\n     " << list(p.childNames) << "\n";
        if (!p.prohibitedChildNames.empty())
            o << "\nProhibited child names:\n     " << list(p.prohibitedChildNames) << "\n";
        if (!p.propertyNames.empty()) o << "\nProperty names:\n     " << list(p.propertyNames) << "\n";
        if (!p.propertyStacks.empty()) o << "\nProperty stacks:";
        for (auto& [path, s] : p.propertyStacks) o << "\n" << path << ":" << stack(s);
        if (!p.propertyStacks.empty()) o << "\n";
        if (!p.relationshipTargets.empty()) o << "\nRelationship targets:";
        for (auto& [path, t] : p.relationshipTargets) o << "\n" << path << ":" << targets(t);
        if (!p.relationshipTargets.empty()) o << "\n";
        if (!p.attributeConnections.empty()) o << "\nAttribute connections:";
        for (auto& [path, t] : p.attributeConnections) o << "\n" << path << ":" << targets(t);
        if (!p.attributeConnections.empty()) o << "\n";
        o << "\n";
    }
    return o.str();
}

}  // namespace heliograph::test
