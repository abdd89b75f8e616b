// heliograph cache stats | verify | gc --max-size SIZE [--cache DIR]: the artifact cache.
#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "pipeline/engine/artifact_cache.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace heliograph::cli {
using nlohmann::json;

namespace {
struct CacheArgs {
    std::string cache;
    std::string maxSize;
    bool json = false;
    bool repair = false;
};

std::string human(std::uint64_t b) {
    if (b >= (1ull << 30)) return fmt::format("{:.2f} GiB", b / double(1ull << 30));
    if (b >= (1ull << 20)) return fmt::format("{:.2f} MiB", b / double(1ull << 20));
    if (b >= (1ull << 10)) return fmt::format("{:.1f} KiB", b / 1024.0);
    return fmt::format("{} B", b);
}
}  // namespace

Command registerCache(CLI::App& app) {
    auto* cmd = app.add_subcommand("cache", "inspect, verify and trim the artifact cache");
    auto a = std::make_shared<CacheArgs>();
    cmd->add_option("--cache", a->cache, "cache directory (default $XDG_CACHE_HOME/heliograph)");
    cmd->add_flag("--json", a->json, "machine-readable output");
    cmd->require_subcommand(1);
    auto* stats = cmd->add_subcommand("stats", "entries and bytes per stage");
    auto* verify = cmd->add_subcommand("verify", "hash every file of every entry against its manifest");
    verify->add_flag("--repair", a->repair, "remove damaged entries (the next run rebuilds them)");
    auto* gc = cmd->add_subcommand("gc", "evict least-recently-used entries down to a size");
    gc->add_option("--max-size", a->maxSize, "largest total to keep, e.g. 2G, 500M")->required();
    for (auto* sub : {stats, verify, gc}) {
        sub->add_option("--cache", a->cache, "cache directory (default $XDG_CACHE_HOME/heliograph)");
        sub->add_flag("--json", a->json, "machine-readable output");
    }

    return [a, stats, verify, gc]() {
        std::uint64_t max = 0;
        if (gc->parsed()) {
            // Options first, before anything is read.
            try {
                max = engine::parseByteSize(a->maxSize);
            } catch (const std::exception&) {
                throw InputError("--max-size", "expected a size such as 2G, 500M, 100k or a byte count, not '" +
                                                   a->maxSize + "'");
            }
        }
        const std::filesystem::path root = a->cache.empty() ? engine::defaultCacheDir() : std::filesystem::path(a->cache);
        // Looking at a cache never makes one: a mistyped --cache is a mistake, not a new cache.
        std::error_code ec;
        if (!a->cache.empty() && !std::filesystem::is_directory(root, ec))
            throw InputError("--cache", root.string() + " is not a directory");
        if (a->cache.empty() && !std::filesystem::is_directory(root, ec)) {
            std::cout << fmt::format("{}: no cache yet (0 entries)\n", root.string());
            return 0;
        }
        engine::ArtifactCache cache(root);
        if (stats->parsed()) {
            std::map<std::string, std::pair<std::size_t, std::uint64_t>> byStage;
            std::uint64_t total = 0;
            auto entries = cache.entries();
            for (const auto& e : entries) {
                auto& s = byStage[e.stage.empty() ? "?" : e.stage];
                ++s.first;
                s.second += e.bytes;
                total += e.bytes;
            }
            if (a->json) {
                json j = {{"cache", cache.root().string()}, {"entries", entries.size()}, {"bytes", total}};
                for (const auto& [stage, s] : byStage) j["stages"][stage] = {{"entries", s.first}, {"bytes", s.second}};
                std::cout << j.dump(2) << "\n";
            } else {
                std::cout << fmt::format("{}: {} entries, {}\n", cache.root().string(), entries.size(), human(total));
                for (const auto& [stage, s] : byStage)
                    std::cout << fmt::format("  {:<18} {:>6} entries  {:>12}\n", stage, s.first, human(s.second));
            }
            return 0;
        }
        if (verify->parsed()) {
            auto findings = cache.verify();
            std::size_t bad = 0;
            json list = json::array();
            for (const auto& f : findings) {
                if (f.problem.empty()) continue;
                ++bad;
                list.push_back({{"key", f.key}, {"stage", f.stage}, {"problem", f.problem}});
                if (!a->json) std::cout << fmt::format("damaged: {} ({}): {}\n", f.key, f.stage, f.problem);
                if (a->repair) cache.discard(f.key);
            }
            if (a->json) std::cout << json({{"entries", findings.size()}, {"damaged", list}}).dump(2) << "\n";
            else std::cout << fmt::format("{} entries verified, {} damaged{}\n", findings.size(), bad,
                                          bad && a->repair ? " (removed)" : "");
            return bad ? 1 : 0;
        }
        auto evicted = cache.gc(max);
        std::uint64_t freed = 0;
        for (const auto& e : evicted) freed += e.bytes;
        if (a->json)
            std::cout << json({{"evicted", evicted.size()}, {"bytes_freed", freed}}).dump(2) << "\n";
        else
            std::cout << fmt::format("evicted {} entries ({}), least recently used first\n", evicted.size(), human(freed));
        return 0;
    };
}

}  // namespace heliograph::cli
