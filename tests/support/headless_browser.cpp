#include "tests/support/headless_browser.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

extern char** environ;

namespace heliograph::test {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<fs::path> chromiumPath() {
    for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
        if (::access(p, X_OK) == 0) return fs::path(p);
    return std::nullopt;
}

std::vector<std::uint8_t> base64Decode(const std::string& in) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<std::uint8_t> out;
    int bits = 0, acc = 0;
    for (char c : in) {
        int v = value(c);
        if (v < 0) continue;
        acc = (acc << 6) | v, bits += 6;
        if (bits >= 8) bits -= 8, out.push_back(std::uint8_t((acc >> bits) & 0xFF));
    }
    return out;
}

}  // namespace

std::optional<std::string> HeadlessBrowser::unavailable() {
    if (!chromiumPath()) return "chromium is not installed (Debian's chromium package); the browser test is skipped";
    return std::nullopt;
}

HeadlessBrowser::HeadlessBrowser(const fs::path& profile, int width, int height) {
    auto exe = chromiumPath();
    if (!exe) throw std::runtime_error(*unavailable());
    // A browser that exits early must be an error of send(), not a SIGPIPE that kills the test.
    ::signal(SIGPIPE, SIG_IGN);
    int in[2], out[2];  // in: we write, the browser reads fd 3; out: the browser writes fd 4
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 3);
    posix_spawn_file_actions_adddup2(&actions, out[1], 4);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const std::string profileArg = "--user-data-dir=" + profile.string();
    const std::string sizeArg = "--window-size=" + std::to_string(width) + "," + std::to_string(height);
    std::vector<std::string> args = {exe->string(), "--headless", "--no-sandbox", "--disable-gpu",
                                     "--disable-background-networking", "--disable-component-update",
                                     "--disable-sync", "--no-first-run", "--mute-audio", profileArg, sizeArg,
                                     "--autoplay-policy=no-user-gesture-required", "--remote-debugging-pipe",
                                     "about:blank"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, exe->c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    toBrowser_ = in[1];
    fromBrowser_ = out[0];
    if (rc != 0) throw std::runtime_error("cannot start chromium");
    // The page target chromium opened with about:blank; attach to it (flat sessions).
    std::string target;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (target.empty()) {
        json r = call("Target.getTargets", json::object());
        for (const auto& t : r["targetInfos"])
            if (t.value("type", "") == "page") target = t.value("targetId", "");
        if (target.empty() && std::chrono::steady_clock::now() > deadline)
            throw std::runtime_error("chromium opened no page");
    }
    json a = call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}});
    session_ = a.value("sessionId", "");
    call("Page.enable");
    call("Network.enable");
    call("Runtime.enable");
    call("Emulation.setDeviceMetricsOverride",
         {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
}

HeadlessBrowser::~HeadlessBrowser() {
    if (toBrowser_ >= 0) ::close(toBrowser_);
    if (fromBrowser_ >= 0) ::close(fromBrowser_);
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        int status = 0;
        for (int i = 0; i < 50 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) ::usleep(100000);
        if (::waitpid(pid_, &status, WNOHANG) == 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
        }
    }
}

void HeadlessBrowser::send(const json& message) {
    std::string text = message.dump();
    text.push_back('\0');
    std::size_t at = 0;
    while (at < text.size()) {
        ssize_t n = ::write(toBrowser_, text.data() + at, text.size() - at);
        if (n <= 0) throw std::runtime_error("the browser closed its pipe");
        at += std::size_t(n);
    }
}

json HeadlessBrowser::receive(std::chrono::steady_clock::time_point deadline) {
    for (;;) {
        if (auto nul = buffer_.find('\0'); nul != std::string::npos) {
            json m = json::parse(buffer_.substr(0, nul));
            buffer_.erase(0, nul + 1);
            if (m.value("method", "") == "Network.requestWillBeSent")
                urls_.push_back(m["params"]["request"].value("url", ""));
            return m;
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) throw std::runtime_error("the browser did not answer in time");
        pollfd p{fromBrowser_, POLLIN, 0};
        if (::poll(&p, 1, int(left.count())) <= 0) continue;
        char chunk[65536];
        ssize_t n = ::read(fromBrowser_, chunk, sizeof chunk);
        if (n <= 0) throw std::runtime_error("the browser exited");
        buffer_.append(chunk, std::size_t(n));
    }
}

json HeadlessBrowser::call(const std::string& method, json params, std::chrono::seconds timeout) {
    const int id = nextId_++;
    json m = {{"id", id}, {"method", method}, {"params", std::move(params)}};
    if (!session_.empty()) m["sessionId"] = session_;
    send(m);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        json r;
        try {
            r = receive(deadline);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(method + ": " + e.what());
        }
        if (r.contains("id") && r["id"] == id) {
            if (r.contains("error")) throw std::runtime_error(method + ": " + r["error"].dump());
            return r.value("result", json::object());
        }
        if (r.contains("method")) events_.push_back(std::move(r));
    }
}

json HeadlessBrowser::waitFor(const std::string& method, std::chrono::seconds timeout) {
    for (auto it = events_.begin(); it != events_.end(); ++it)
        if (it->value("method", "") == method) {
            json e = *it;
            events_.erase(it);
            return e;
        }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        json r;
        try {
            r = receive(deadline);
        } catch (const std::runtime_error& e) {
            throw std::runtime_error("waiting for " + method + ": " + e.what());
        }
        if (r.value("method", "") == method) return r;
        if (r.contains("method")) events_.push_back(std::move(r));
    }
}

void HeadlessBrowser::open(const std::string& url) {
    events_.clear();
    call("Page.navigate", {{"url", url}});
    waitFor("Page.loadEventFired");
}

json HeadlessBrowser::evaluate(const std::string& expression) {
    json r = call("Runtime.evaluate", {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}});
    if (r.contains("exceptionDetails")) throw std::runtime_error("page script failed: " + r["exceptionDetails"].dump());
    return r["result"].value("value", json());
}

void HeadlessBrowser::press(const std::string& key, int keyCode) {
    for (const char* type : {"keyDown", "keyUp"})
        call("Input.dispatchKeyEvent", {{"type", type},
                                        {"key", key},
                                        {"code", key},
                                        {"windowsVirtualKeyCode", keyCode},
                                        {"nativeVirtualKeyCode", keyCode}});
}

std::vector<std::uint8_t> HeadlessBrowser::screenshot() {
    json r = call("Page.captureScreenshot", {{"format", "png"}, {"captureBeyondViewport", true}});
    return base64Decode(r.value("data", ""));
}

std::vector<std::string> HeadlessBrowser::requestedUrls() { return urls_; }

}  // namespace heliograph::test
