// Progress (pipeline/engine/progress.h) in its three modes, written to a file and read back:
// JSON lines carry the counts and end complete, with an ETA from the mean time of the stages that
// ran; the live line redraws in place with scenes, stages, the stage running and the ETA, and a
// warning gets a line of its own; quiet prints the warning only.
#include "pipeline/engine/progress.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace heliograph::engine {
namespace {

std::string readBack(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
    std::fclose(f);
    return out;
}

// Two scenes: Import a (ran, 0.5 s), Publish a (cached), a warning, Publish b (ran, 1.5 s).
std::string drive(Progress::Mode mode) {
    std::FILE* f = std::tmpfile();
    {
        Progress p(f, mode);
        p.setTotal(3);
        p.countScenes(2, "Publish");
        p.started("Import a");
        p.finished("Import a", "ran", 0.5);
        p.started("Publish a");
        p.finished("Publish a", "cached", 0.0);
        p.message("warning: a.usda:3:1: something left out");
        p.started("Publish b");
        p.finished("Publish b", "ran", 1.5);
        p.done();
    }
    return readBack(f);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t at = 0;
    for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) out.push_back(text.substr(at, nl - at));
    if (at < text.size()) out.push_back(text.substr(at));
    return out;
}

TEST(Progress, JsonLinesCountStagesAndScenesToCompletion) {
    std::vector<nlohmann::json> events;
    for (const auto& l : lines(drive(Progress::Mode::JsonLines))) {
        events.push_back(nlohmann::json::parse(l, nullptr, false));
        ASSERT_FALSE(events.back().is_discarded()) << "not JSON: " << l;
    }
    ASSERT_EQ(events.size(), 8u);
    EXPECT_EQ(events[0]["event"], "started");
    EXPECT_EQ(events[0]["stage"], "Import a");
    EXPECT_EQ(events[1]["event"], "finished");
    EXPECT_EQ(events[1]["status"], "ran");
    EXPECT_EQ(events[1]["stages_done"], 1);
    EXPECT_EQ(events[1]["stages_total"], 3);
    EXPECT_EQ(events[1]["scenes_done"], 0);
    EXPECT_DOUBLE_EQ(events[1]["eta_s"].get<double>(), 0.5 * 2);  // mean of what ran x stages left
    EXPECT_EQ(events[3]["scenes_done"], 1) << "a cached Publish completes its scene too";
    EXPECT_DOUBLE_EQ(events[3]["eta_s"].get<double>(), 0.5 * 1);
    EXPECT_EQ(events[4]["event"], "message");
    EXPECT_EQ(events[4]["message"], "warning: a.usda:3:1: something left out");
    EXPECT_EQ(events.back()["event"], "done");
    EXPECT_EQ(events.back()["stages_done"], 3);
    EXPECT_EQ(events.back()["scenes_done"], 2);
    EXPECT_EQ(events.back()["scenes_total"], 2);
    EXPECT_DOUBLE_EQ(events.back()["eta_s"].get<double>(), 0.0);
}

TEST(Progress, TheLiveLineRedrawsInPlaceAndWarningsGetTheirOwnLine) {
    const std::string out = drive(Progress::Mode::Live);
    EXPECT_NE(out.find('\r'), std::string::npos);
    EXPECT_NE(out.find("scenes 1/2  stages 2/3"), std::string::npos) << out;
    EXPECT_NE(out.find("scenes 2/2  stages 3/3"), std::string::npos) << out;
    EXPECT_NE(out.find("Import a"), std::string::npos) << "the stage running now";
    EXPECT_NE(out.find("ETA 1 s"), std::string::npos) << out;
    // The warning: the live line cleared, the warning and a newline, then the line again.
    const auto w = out.find("warning: a.usda:3:1: something left out\n");
    ASSERT_NE(w, std::string::npos) << out;
    EXPECT_EQ(out[w - 1], '\r');
    EXPECT_EQ(out.back(), '\n') << "done() ends the live line";
    EXPECT_EQ(out.find('{'), std::string::npos);
}

TEST(Progress, QuietPrintsTheWarningsOnly) {
    EXPECT_EQ(drive(Progress::Mode::Quiet), "warning: a.usda:3:1: something left out\n");
}

TEST(Progress, TheModeFollowsJsonAndTheTerminal) {
    EXPECT_EQ(Progress::modeFor(true), Progress::Mode::JsonLines);
    std::FILE* f = std::tmpfile();
    EXPECT_EQ(Progress::modeFor(false, f), Progress::Mode::Quiet) << "a file is not a terminal";
    std::fclose(f);
}

}  // namespace
}  // namespace heliograph::engine
