// The engine with toy stages: keys, memoisation, the cache (verification, corruption, gc, locks),
// demand (cached sinks run nothing), failure isolation and the file index.
#include "pipeline/engine/artifact_cache.h"
#include "pipeline/engine/executor.h"
#include "pipeline/engine/file_index.h"
#include "pipeline/engine/graph.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <unistd.h>

namespace heliograph::engine {
namespace {
namespace fs = std::filesystem;

std::atomic<int> g_runs{0};

// Produces a number; persistent; counts its runs.
class NumberStage final : public Stage {
public:
    NumberStage(int value, bool fail = false) : value_(value), fail_(fail) {}
    std::string name() const override { return "Number"; }
    std::uint32_t version() const override { return 1; }
    const std::type_info& outputType() const override { return typeid(int); }
    void describe(KeyBuilder& k) const override { k.add("value", value_).add("fail", fail_); }
    Value run(const Inputs&, StageContext&) const override {
        ++g_runs;
        if (fail_) throw InputError("number.txt", "broken input");
        return Value::make<int>(value_);
    }
    bool persistent() const override { return true; }
    void save(const Value& v, ArtifactWriter& w, StageContext&) const override { w.write("n.txt", std::to_string(*v.get<int>())); }
    Value load(const ArtifactReader& r, StageContext&) const override { return Value::make<int>(std::stoi(r.readText("n.txt"))); }
    nlohmann::json summarize(const Value& v) const override { return {{"n", *v.get<int>()}}; }

private:
    int value_;
    bool fail_;
};

// Adds its inputs (second optional); not persistent.
class SumStage final : public Stage {
public:
    std::string name() const override { return "Sum"; }
    std::uint32_t version() const override { return 1; }
    std::vector<PinSpec> inputPins() const override { return {pin<int>("a"), pin<int>("b", true)}; }
    const std::type_info& outputType() const override { return typeid(int); }
    void describe(KeyBuilder&) const override {}
    Value run(const Inputs& in, StageContext&) const override {
        ++g_runs;
        return Value::make<int>(*in.get<int>(0) + (in.wired(1) ? *in.get<int>(1) : 0));
    }
};

// A sink that is "up to date" once it has run with a key (remembered in a set it shares).
class SinkStage final : public Stage {
public:
    explicit SinkStage(std::shared_ptr<std::set<std::string>> done) : done_(std::move(done)) {}
    std::string name() const override { return "Sink"; }
    std::uint32_t version() const override { return 1; }
    std::vector<PinSpec> inputPins() const override { return {artifactPin("number")}; }
    const std::type_info& outputType() const override { return typeid(std::string); }
    void describe(KeyBuilder&) const override {}
    Value run(const Inputs& in, StageContext&) const override {
        ++g_runs;
        std::string text = in.artifact(0)->readText("n.txt");
        return Value::make<std::string>(text);
    }
    bool upToDate(const std::string& key) const override { return done_->count(key) > 0; }

private:
    std::shared_ptr<std::set<std::string>> done_;
};

struct Fixture : ::testing::Test {
    fs::path dir = test::scratchDir();
    ArtifactCache cache{dir / "cache"};
    GpuContext gpu;
    void SetUp() override { g_runs = 0; }
};

TEST_F(Fixture, KeysDependOnParametersInputsAndStageVersion) {
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(1), {});
    auto b = g.add(std::make_shared<NumberStage>(2), {});
    auto a2 = g.add(std::make_shared<NumberStage>(1), {});
    EXPECT_EQ(a, a2) << "same key is the same node";
    EXPECT_NE(g.node(a).key, g.node(b).key);
    auto s1 = g.add(std::make_shared<SumStage>(), {a, b});
    auto s2 = g.add(std::make_shared<SumStage>(), {b, a});
    auto s3 = g.add(std::make_shared<SumStage>(), {a, std::nullopt});
    EXPECT_NE(g.node(s1).key, g.node(s2).key);
    EXPECT_NE(g.node(s1).key, g.node(s3).key);
    EXPECT_NE(g.node(s1).keyText.find("input:a="), std::string::npos);
    EXPECT_THROW(g.add(std::make_shared<SumStage>(), {std::nullopt, a}), std::logic_error) << "required pin unwired";
}

TEST_F(Fixture, SharedNodesRunOnceAndPersistentOnesAreCachedAcrossRuns) {
    for (int run = 0; run < 2; ++run) {
        Graph g;
        auto a = g.add(std::make_shared<NumberStage>(20), {}, {{"scene", {"s1"}}});
        auto a2 = g.add(std::make_shared<NumberStage>(20), {}, {{"scene", {"s2"}}});
        auto s1 = g.add(std::make_shared<SumStage>(), {a, std::nullopt});
        auto s2 = g.add(std::make_shared<SumStage>(), {a2, a2});
        Executor ex(g, cache, gpu, {4});
        EXPECT_EQ(*ex.obtain(s1).get<int>(), 20);
        EXPECT_EQ(*ex.obtain(s2).get<int>(), 40);
        EXPECT_EQ(ex.record(a).status, run == 0 ? Status::Ran : Status::Cached);
        auto report = ex.report();
        EXPECT_EQ(report[0]["scenes"].size(), 2u);
    }
    EXPECT_EQ(g_runs, 1 + 2 + 2) << "Number once in all, Sum twice per run";
    EXPECT_FALSE(gpu.created()) << "no stage asked for the GPU";
}

TEST_F(Fixture, CorruptEntryIsReportedDiscardedAndRebuilt) {
    std::string key;
    {
        Graph g;
        auto a = g.add(std::make_shared<NumberStage>(7), {});
        Executor ex(g, cache, gpu, {1});
        ex.obtain(a);
        key = g.node(a).key;
    }
    // Flip the artifact's bytes, keeping the size: only the hash can tell.
    writeFileAtomic(cache.entryDir(key) / "n.txt", std::string("9"));
    EXPECT_FALSE(cache.verifyEntry(key).problem.empty());
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(7), {});
    Executor ex(g, cache, gpu, {1});
    EXPECT_EQ(*ex.obtain(a).get<int>(), 7) << "the damaged value is never used";
    EXPECT_EQ(ex.record(a).status, Status::Ran);
    EXPECT_EQ(ex.record(a).reason, "cache entry was damaged: rebuilt");
    EXPECT_FALSE(ex.record(a).warnings.empty());
    EXPECT_TRUE(cache.verifyEntry(key).problem.empty());
}

TEST_F(Fixture, DamagedManifestCountsAsCorrupt) {
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(3), {});
    { Executor ex(g, cache, gpu, {1}); ex.obtain(a); }
    writeFileAtomic(cache.entryDir(g.node(a).key) / "manifest.json", std::string("{ trunc"));
    EXPECT_THROW(cache.open(g.node(a).key), CorruptEntry);
    auto findings = cache.verify();
    ASSERT_EQ(findings.size(), 1u);
    EXPECT_FALSE(findings[0].problem.empty());
}

TEST_F(Fixture, UpToDateSinksRunNothingUpstream) {
    auto done = std::make_shared<std::set<std::string>>();
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(5), {}, {{"scene", {"s"}}});
    auto sink = g.add(std::make_shared<SinkStage>(done), {a}, {{"scene", {"s"}}});
    {
        Executor ex(g, cache, gpu, {1});
        ex.runSinks({sink});
        EXPECT_EQ(ex.record(sink).status, Status::Ran);
        EXPECT_EQ(*ex.obtain(sink).get<std::string>(), "5");
    }
    EXPECT_EQ(g_runs, 2);
    {
        // The artifact pin reads the entry's files: Number is not loaded, let alone run.
        Executor ex(g, cache, gpu, {1});
        ex.runSinks({sink});
        EXPECT_EQ(ex.record(a).status, Status::Cached);
        EXPECT_EQ(ex.record(a).reason, "in cache (files used directly)");
    }
    EXPECT_EQ(g_runs, 3);
    done->insert(g.node(sink).key);
    {
        Executor ex(g, cache, gpu, {1});
        ex.runSinks({sink});
        EXPECT_EQ(ex.record(sink).status, Status::Cached);
        EXPECT_EQ(ex.record(a).status, Status::Pending) << "not touched at all";
        EXPECT_EQ(ex.report()[0]["status"], "cached");
    }
    EXPECT_EQ(g_runs, 3);
}

TEST_F(Fixture, OneFailureFailsItsConsumersOnly) {
    Graph g;
    auto bad = g.add(std::make_shared<NumberStage>(1, true), {}, {{"scene", {"broken"}}});
    auto good = g.add(std::make_shared<NumberStage>(2), {}, {{"scene", {"fine"}}});
    auto s1 = g.add(std::make_shared<SumStage>(), {bad, std::nullopt}, {{"scene", {"broken"}}});
    auto s2 = g.add(std::make_shared<SumStage>(), {good, std::nullopt}, {{"scene", {"fine"}}});
    Executor ex(g, cache, gpu, {2});
    ex.runSinks({s1, s2});
    EXPECT_EQ(ex.record(bad).status, Status::Failed);
    EXPECT_TRUE(ex.record(bad).inputError);
    EXPECT_EQ(ex.record(s1).status, Status::Failed);
    EXPECT_EQ(ex.record(s1).reason, "an input failed");
    EXPECT_NE(ex.record(s1).error.find("broken input"), std::string::npos);
    EXPECT_EQ(ex.record(s2).status, Status::Ran);
}

TEST_F(Fixture, SummaryComesFromTheCacheWithoutLoading) {
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(11), {});
    { Executor ex(g, cache, gpu, {1}); EXPECT_EQ(ex.summary(a)["n"], 11); }
    Executor ex(g, cache, gpu, {1});
    EXPECT_EQ(ex.summary(a)["n"], 11);
    EXPECT_EQ(ex.record(a).status, Status::Cached);
    EXPECT_EQ(g_runs, 1);
}

TEST_F(Fixture, GcEvictsLeastRecentlyUsed) {
    Graph g;
    std::vector<NodeId> ids;
    for (int i = 0; i < 4; ++i) ids.push_back(g.add(std::make_shared<NumberStage>(100 + i), {}));
    {
        Executor ex(g, cache, gpu, {1});
        for (auto id : ids) {
            ex.obtain(id);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    // Use the first one again: it becomes the most recent.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    (void)cache.open(g.node(ids[0]).key);
    auto all = cache.entries();
    std::uint64_t one = all[0].bytes;
    auto evicted = cache.gc(2 * one + one / 2);
    ASSERT_EQ(evicted.size(), 2u);
    EXPECT_FALSE(cache.contains(g.node(ids[1]).key));
    EXPECT_FALSE(cache.contains(g.node(ids[2]).key));
    EXPECT_TRUE(cache.contains(g.node(ids[0]).key));
    EXPECT_TRUE(cache.contains(g.node(ids[3]).key));
}

TEST_F(Fixture, GcSkipsLockedEntries) {
    Graph g;
    auto a = g.add(std::make_shared<NumberStage>(1), {});
    { Executor ex(g, cache, gpu, {1}); ex.obtain(a); }
    FileLock held = cache.lockShared(g.node(a).key);
    EXPECT_TRUE(cache.gc(0).empty());
    held.release();
    EXPECT_EQ(cache.gc(0).size(), 1u);
}

TEST_F(Fixture, ExclusiveLockWaitsForTheHolder) {
    FileLock first = cache.lock("00112233445566778899aabbccddeeff");
    std::atomic<bool> got{false};
    std::thread t([&] {
        FileLock second = cache.lock("00112233445566778899aabbccddeeff");
        got = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_FALSE(got);
    first.release();
    t.join();
    EXPECT_TRUE(got);
}

TEST_F(Fixture, StaleTempDirectoriesOfDeadProcessesAreRemoved) {
    fs::create_directories(cache.root() / "tmp" / "abcd1234.999999999.0.1");
    cache.cleanStaleTemps();
    EXPECT_FALSE(fs::exists(cache.root() / "tmp" / "abcd1234.999999999.0.1"));
}

// A shared cache: a pid from another host says nothing here. Its temp directory stays while it
// may still be written, and goes once it is older than a day (that host died mid-write).
TEST_F(Fixture, TempDirectoriesOfOtherHostsAreJudgedByAgeNotPid) {
    char name[256] = {};
    ASSERT_EQ(::gethostname(name, sizeof name - 1), 0);
    std::string host = name;
    for (char& c : host)
        if (c == '.' || c == '/' || c == '@') c = '-';
    const fs::path tmp = cache.root() / "tmp";
    const fs::path mineDead = tmp / ("abcd1234.999999999@" + host + ".0.1");
    const fs::path otherFresh = tmp / "abcd1234.999999999@another-node.0.1";
    const fs::path otherOld = tmp / "abcd1234.old.999999998@another-node.0.2";
    for (const auto& p : {mineDead, otherFresh, otherOld}) fs::create_directories(p);
    fs::last_write_time(otherOld, fs::file_time_type::clock::now() - std::chrono::hours(25));
    cache.cleanStaleTemps();
    EXPECT_FALSE(fs::exists(mineDead)) << "this host, dead pid";
    EXPECT_TRUE(fs::exists(otherFresh)) << "another host's writer may be alive";
    EXPECT_FALSE(fs::exists(otherOld)) << "another host's, a day old";
}

// Temp directories name the writer's pid and host: what the judgement above reads.
TEST_F(Fixture, TempDirectoriesNameTheirPidAndHost) {
    auto w = cache.create("00112233445566778899aabbccddeeff");
    const std::string name = w->dir().filename().string();
    EXPECT_NE(name.find("." + std::to_string(::getpid()) + "@"), std::string::npos) << name;
}

TEST_F(Fixture, FileIndexRehashesOnlyChangedStats) {
    fs::path f = dir / "a.txt";
    writeFileAtomic(f, std::string("hello"));
    std::string h;
    {
        FileIndex idx(dir / "index.json");
        h = idx.hash(f);
        idx.setFacts(f, "refs", {"x"});
        idx.save();
        EXPECT_EQ(idx.hashed(), 1u);
    }
    {
        FileIndex idx(dir / "index.json");
        EXPECT_EQ(idx.hash(f), h);
        EXPECT_EQ(idx.hashed(), 0u) << "stat unchanged: not read";
        EXPECT_EQ(idx.facts(f, "refs"), nlohmann::json({"x"}));
    }
    // Touch: same bytes, new mtime. One re-hash, same hash, facts kept.
    fs::last_write_time(f, fs::last_write_time(f) + std::chrono::seconds(3));
    {
        FileIndex idx(dir / "index.json");
        EXPECT_EQ(idx.hash(f), h);
        EXPECT_EQ(idx.hashed(), 1u);
        EXPECT_EQ(idx.facts(f, "refs"), nlohmann::json({"x"}));
        idx.save();
    }
    writeFileAtomic(f, std::string("hellO"));
    FileIndex idx(dir / "index.json");
    EXPECT_NE(idx.hash(f), h);
    EXPECT_TRUE(idx.facts(f, "refs").is_null()) << "facts of other bytes are dropped";
}

TEST(ByteSize, Parses) {
    EXPECT_EQ(parseByteSize("2G"), 2ull << 30);
    EXPECT_EQ(parseByteSize("512M"), 512ull << 20);
    EXPECT_EQ(parseByteSize("100k"), 102400u);
    EXPECT_EQ(parseByteSize("77"), 77u);
    EXPECT_THROW(parseByteSize("3Q"), std::invalid_argument);
}

}  // namespace
}  // namespace heliograph::engine
