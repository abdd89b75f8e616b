// The PATHS section: a tree of path elements in depth-first order. Before crate 0.4.0 each
// element is a header (path index, element token, has-child / has-sibling bits) followed, when
// it has both, by the file offset of its next sibling; from 0.4.0 three compressed integer arrays
// (path indices, element tokens negated for properties, jumps). OU reads the tree recursively and
// in parallel; a hostile tree can make that revisit elements without end, so this reads it with
// an explicit stack and refuses any element reached twice.
#include "formats/usd/crate_codec.h"
#include "formats/usd/crate_cursor.h"
#include "formats/usd/crate_sections.h"

#include <optional>
#include <unordered_set>

namespace heliograph::usd {

namespace {

bool validPrimName(std::string_view n) {
    return !n.empty() && n.find_first_of("/.{}[]<>") == std::string_view::npos;
}
bool validPropertyName(std::string_view n) {
    return !n.empty() && n.find_first_of("/{}[]<>") == std::string_view::npos;
}

// Appends one path element, as SdfPath::AppendElementToken / AppendProperty do.
CratePath appendElement(const CratePath& parent, const std::string& element, bool property) {
    const SdfPath& p = parent.path;
    if (!parent.usable) return {SdfPath(p.str() + (property ? "." : "") + element), false};
    if (property) {
        if (p.isPropertyPath()) return {SdfPath(p.str() + "." + element), false};  // a relational attribute
        if (!validPropertyName(element)) crateCorrupt(fmt::format("invalid property name '{}' under <{}>", element, p.str()));
        return {p.appendProperty(element), true};
    }
    if (!element.empty() && (element[0] == '[' || element[0] == '.'))  // target, mapper or relational attribute
        return {SdfPath(p.str() + element), false};
    if (p.isPropertyPath()) return {SdfPath(p.str() + element), false};
    if (!element.empty() && element[0] == '{') {
        auto eq = element.find('=');
        if (eq == std::string::npos || element.back() != '}' || eq == 1)
            crateCorrupt(fmt::format("invalid variant selection '{}' under <{}>", element, p.str()));
        std::string set = element.substr(1, eq - 1), selection = element.substr(eq + 1, element.size() - eq - 2);
        if (!validPrimName(set) || (!selection.empty() && !validPrimName(selection)))
            crateCorrupt(fmt::format("invalid variant selection '{}' under <{}>", element, p.str()));
        return {p.appendVariantSelection(set, selection), true};
    }
    if (!validPrimName(element)) crateCorrupt(fmt::format("invalid prim name '{}' under <{}>", element, p.str()));
    return {p.appendChild(element), true};
}

// Assigns path `index` once, keeping the total text within a budget so a small file cannot make
// paths of gigabytes (each SdfPath here holds its whole text).
struct PathTable {
    CrateFile& file;
    std::vector<bool> assigned;
    std::uint64_t budget;

    PathTable(CrateFile& f, std::uint64_t count, std::uint64_t fileSize)
        : file(f), assigned(count), budget(64ull * 1024 * 1024 + 32 * fileSize) {
        file.paths.assign(count, CratePath{SdfPath(), false});
    }

    void set(std::uint32_t index, CratePath path) {
        if (index >= file.paths.size())
            crateCorrupt(fmt::format("PATHS names path {} of {}", index, file.paths.size()));
        if (assigned[index]) crateCorrupt(fmt::format("PATHS assigns path {} twice", index));
        if (path.path.str().size() > budget) crateCorrupt("PATHS expands to more path text than the file can hold");
        budget -= path.path.str().size();
        assigned[index] = true;
        file.paths[index] = std::move(path);
    }
    const CratePath& get(std::uint32_t index) const { return file.paths[index]; }
};

void readCompressedTree(CrateCursor& at, std::uint64_t count, CrateFile& file) {
    const std::uint64_t n = at.read<std::uint64_t>("PATHS encoded count");
    std::vector<std::uint32_t> pathIndexes = readCompressedInts32(at, n, "PATHS indices");
    std::vector<std::uint32_t> elements = readCompressedInts32(at, n, "PATHS element tokens");
    std::vector<std::uint32_t> jumps = readCompressedInts32(at, n, "PATHS jumps");
    // Every path but the empty one is encoded (OU _WritePaths), so the table is at most one longer.
    if (count > n + 1) crateCorrupt(fmt::format("PATHS claims {} paths but encodes {}", count, n));
    PathTable table(file, count, at.size());
    for (std::uint32_t e : elements) {
        const auto t = static_cast<std::int32_t>(e);
        const std::uint64_t magnitude = t < 0 ? 0ull - static_cast<std::int64_t>(t) : static_cast<std::uint64_t>(t);
        if (magnitude >= table.file.tokens.size())
            crateCorrupt(fmt::format("PATHS names token {} of {}", magnitude, table.file.tokens.size()));
    }
    if (n == 0) return;
    struct Pending {
        std::uint64_t item;
        std::uint32_t parent;
    };
    std::vector<Pending> stack;
    std::vector<bool> visited(n);
    auto walk = [&](std::uint64_t i, std::optional<std::uint32_t> parent) {
        for (;;) {
            if (i >= n) crateCorrupt(fmt::format("PATHS jumps to entry {} of {}", i, n));
            if (visited[i]) crateCorrupt(fmt::format("PATHS reaches entry {} twice: the path tree has a cycle", i));
            visited[i] = true;
            const std::uint32_t index = pathIndexes[i];
            const auto token = static_cast<std::int32_t>(elements[i]);
            if (!parent) {
                table.set(index, {SdfPath::absoluteRoot(), true});
                parent = index;  // the root's siblings are read as its children, as OU does
            } else {
                const std::uint32_t tokenIndex = static_cast<std::uint32_t>(token < 0 ? -static_cast<std::int64_t>(token) : token);
                table.set(index, appendElement(table.get(*parent), table.file.tokens[tokenIndex], token < 0));
            }
            const auto jump = static_cast<std::int32_t>(jumps[i]);
            const bool hasChild = jump > 0 || jump == -1, hasSibling = jump >= 0;
            if (hasChild && hasSibling) stack.push_back({i + static_cast<std::uint64_t>(jump), *parent});
            if (hasChild) parent = index;
            if (!hasChild && !hasSibling) return;
            ++i;
        }
    };
    walk(0, std::nullopt);
    while (!stack.empty()) {
        Pending p = stack.back();
        stack.pop_back();
        walk(p.item, p.parent);
    }
}

// Before 0.4.0: headers in the file, siblings found by absolute offsets (which can point anywhere,
// so offsets already read are refused).
void readHeaderTree(CrateCursor& at, std::uint64_t count, std::uint64_t sectionEnd, CrateFile& file) {
    const bool padded = file.version == CrateVersion{0, 0, 1};
    const std::uint64_t headerBytes = padded ? 16 : 12;
    const std::uint64_t sectionLeft = sectionEnd - std::min(sectionEnd, at.tell());
    if (count > sectionLeft / headerBytes + 1)
        crateCorrupt(fmt::format("PATHS claims {} paths in {} bytes", count, sectionLeft));
    PathTable table(file, count, at.size());
    struct Pending {
        std::uint64_t offset;
        std::uint32_t parent;
    };
    std::vector<Pending> stack;
    std::unordered_set<std::uint64_t> seen;
    auto walk = [&](std::uint64_t offset, std::optional<std::uint32_t> parent) {
        at.seek(offset);
        for (;;) {
            if (!seen.insert(at.tell()).second)
                crateCorrupt(fmt::format("PATHS reaches the header at byte {} twice: the path tree has a cycle", at.tell()));
            if (padded) at.read<std::uint32_t>("PATHS header");
            const std::uint32_t index = at.read<std::uint32_t>("PATHS header");
            const std::uint32_t token = at.read<std::uint32_t>("PATHS header");
            const std::uint8_t bits = at.read<std::uint8_t>("PATHS header");
            at.take(3, "PATHS header");  // the struct's padding
            if (!parent) {
                table.set(index, {SdfPath::absoluteRoot(), true});
                parent = index;
            } else {
                const bool property = bits & 4;
                table.set(index, appendElement(table.get(*parent), table.file.token(token), property));
            }
            const bool hasChild = bits & 1, hasSibling = bits & 2;
            if (hasChild && hasSibling) {
                const std::int64_t sibling = at.read<std::int64_t>("PATHS sibling offset");
                if (sibling < 0) crateCorrupt(fmt::format("PATHS sibling offset {} is negative", sibling));
                stack.push_back({static_cast<std::uint64_t>(sibling), *parent});
            }
            if (hasChild) parent = index;
            if (!hasChild && !hasSibling) return;
        }
    };
    walk(at.tell(), std::nullopt);
    while (!stack.empty()) {
        Pending p = stack.back();
        stack.pop_back();
        walk(p.offset, p.parent);
    }
}

}  // namespace

void readCratePaths(CrateCursor& at, std::uint64_t sectionEnd, CrateFile& file) {
    // The count sizes the path table only after each reader has checked it against what the
    // section encodes.
    const std::uint64_t count = at.read<std::uint64_t>("PATHS count");
    if (file.version < CrateVersion{0, 4, 0})
        readHeaderTree(at, count, sectionEnd, file);
    else
        readCompressedTree(at, count, file);
}

}  // namespace heliograph::usd
