#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

SdfPath parentPath(const SdfPath& p) {
    if (p.empty() || p.isAbsoluteRoot()) return SdfPath();
    return p.parent();
}

int elementCount(const SdfPath& p) {
    const std::string& s = p.str();
    if (s.empty() || s == "/") return 0;
    int count = 0;
    bool inName = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '{') {
            ++count;
            inName = false;
            while (i < s.size() && s[i] != '}') ++i;
        } else if (c == '/' || c == '.') {
            inName = false;
        } else if (!inName) {
            inName = true;
            ++count;
        }
    }
    return count;
}

std::pair<std::string, std::string> variantSelection(const SdfPath& p) {
    const std::string& s = p.str();
    auto open = s.rfind('{');
    if (open == std::string::npos || s.back() != '}') return {};
    std::string body = s.substr(open + 1, s.size() - open - 2);
    auto eq = body.find('=');
    if (eq == std::string::npos) return {body, {}};
    return {body.substr(0, eq), body.substr(eq + 1)};
}

SdfPath commonPrefix(const SdfPath& a, const SdfPath& b) {
    SdfPath p = a;
    while (!p.empty() && !b.hasPrefix(p)) p = parentPath(p);
    return p.empty() ? SdfPath::absoluteRoot() : p;
}

}  // namespace heliograph::usd::pcp
