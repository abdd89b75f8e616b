// Bytes that keep their storage alive: a memory-mapped file, a sub-range of one (a member of a
// .usdz package), or bytes built in memory. Crate layers hold views into these for as long as the
// layer lives, so array values can be decoded when first asked for instead of when the file opens.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace heliograph::usd {

struct SharedBytes {
    std::string_view data;
    std::shared_ptr<const void> keepAlive;  // owns what `data` points into

    // The bytes [offset, offset + size) of this view, sharing its storage. Clamped to the view.
    SharedBytes slice(std::size_t offset, std::size_t size) const;
};

// Maps `path` read-only. Throws InputError naming `path` when it cannot be opened or mapped.
// An empty file maps to an empty view.
SharedBytes mapFile(const std::string& path);

// Takes ownership of `bytes`.
SharedBytes ownBytes(std::string bytes);

}  // namespace heliograph::usd
