#include "tests/robustness/refusal.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace heliograph::robustness {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = "heliograph: error: ";

// Reads ":123" at `at`; advances past it. False (at unchanged) when there is none.
bool readNumber(const std::string& s, std::size_t& at, int& value) {
    std::size_t p = at;
    if (p >= s.size() || s[p] != ':') return false;
    ++p;
    std::size_t digits = p;
    while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p]))) ++p;
    if (p == digits || p - digits > 9) return false;
    value = std::stoi(s.substr(digits, p - digits));
    at = p;
    return true;
}

}  // namespace

Diagnostic expectRefusal(const RunResult& r, const fs::path& file, Location location) {
    Diagnostic d;
    EXPECT_FALSE(r.timedOut) << describe(r);
    EXPECT_EQ(r.signal, 0) << describe(r);
    EXPECT_EQ(r.status, 2) << describe(r);
    auto lines = r.errLines();
    EXPECT_EQ(lines.size(), 1u) << describe(r);
    if (lines.empty()) return d;
    const std::string& line = lines.front();
    if (std::getenv("HELIOGRAPH_ROBUSTNESS_VERBOSE")) std::printf("    %s\n", line.c_str());
    if (line.rfind(kPrefix, 0) != 0) {
        ADD_FAILURE() << "stderr does not start with '" << kPrefix << "': " << line;
        return d;
    }
    const std::string rest = line.substr(kPrefix.size());
    const std::string name = file.string();
    if (rest.rfind(name, 0) != 0) {
        ADD_FAILURE() << "the error does not start with the file " << name << ": " << line;
        return d;
    }
    d.file = name;
    std::size_t at = name.size();
    // A package member: "pkg.usdz[inner/layer.usda]" names the package too.
    if (at < rest.size() && rest[at] == '[') {
        std::size_t close = rest.find(']', at);
        if (close != std::string::npos) {
            d.file = rest.substr(0, close + 1);
            at = close + 1;
        }
    }
    int l = 0, c = 0;
    std::size_t save = at;
    if (readNumber(rest, at, l) && readNumber(rest, at, c)) {
        d.line = l;
        d.column = c;
    } else {
        at = save;
    }
    if (rest.compare(at, 2, ": ") != 0) {
        ADD_FAILURE() << "expected ': ' after the location: " << line;
        return d;
    }
    d.message = rest.substr(at + 2);
    EXPECT_FALSE(d.message.empty()) << line;
    if (location == Location::Required) {
        EXPECT_GT(d.line, 0) << "no line:column in: " << line;
        EXPECT_GT(d.column, 0) << "no line:column in: " << line;
    }
    return d;
}

Diagnostic expectInspectRefuses(const fs::path& file, Location location, const std::vector<std::string>& extra,
                                const fs::path& named) {
    std::vector<std::string> args = {"inspect", file.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = runHeliograph(args);
    EXPECT_EQ(r.out, "") << "inspect printed before refusing:\n" << describe(r);
    return expectRefusal(r, named.empty() ? file : named, location);
}

Diagnostic expectBakeRefuses(const fs::path& image) {
    const fs::path out = image.parent_path() / (image.filename().string() + ".baked");
    std::error_code ec;
    fs::remove_all(out, ec);
    RunResult r = runHeliograph({"bake", image.string(), "-o", out.string()});
    Diagnostic d = expectRefusal(r, image);
    EXPECT_FALSE(fs::exists(out)) << out << " was created by a refused bake";
    // Nothing else either: no temporary siblings of the output directory left behind.
    for (const auto& e : fs::directory_iterator(image.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(out.filename().string()), std::string::npos)
            << "left behind: " << e.path();
    EXPECT_EQ(r.out, "") << describe(r);
    return d;
}

}  // namespace heliograph::robustness
