// Debian's chromium, headless, driven through the Chrome DevTools Protocol over a pipe
// (--remote-debugging-pipe: NUL-terminated JSON messages on file descriptors 3 and 4), the way
// a test opens a page, asks the page questions, presses keys and takes a screenshot. The browser
// is started by the constructor with a fresh profile and no network services, and stopped (its
// process killed by id and reaped) by the destructor.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>

namespace heliograph::test {

class HeadlessBrowser {
public:
    // Why no browser can be started here (the message a test skips with), or nullopt.
    static std::optional<std::string> unavailable();

    // profile: a fresh, empty directory for --user-data-dir. Throws std::runtime_error when the
    // browser does not start or no page target appears.
    explicit HeadlessBrowser(const std::filesystem::path& profile, int width = 1280, int height = 900);
    ~HeadlessBrowser();
    HeadlessBrowser(const HeadlessBrowser&) = delete;
    HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

    // A command on the page's session; returns its result, throws on an error reply or timeout.
    nlohmann::json call(const std::string& method, nlohmann::json params = nlohmann::json::object(),
                        std::chrono::seconds timeout = std::chrono::seconds(60));
    // Waits for the next event named `method` (events already received count).
    nlohmann::json waitFor(const std::string& method, std::chrono::seconds timeout = std::chrono::seconds(60));
    // Navigates and waits for the load event.
    void open(const std::string& url);
    // Evaluates a JavaScript expression (a promise is awaited) and returns its value.
    nlohmann::json evaluate(const std::string& expression);
    // A key press (keyDown + keyUp) as the keyboard would send it, to the focused element.
    void press(const std::string& key, int keyCode);
    // PNG bytes of the whole page.
    std::vector<std::uint8_t> screenshot();
    // Every URL the page requested so far (Network.requestWillBeSent).
    std::vector<std::string> requestedUrls();

private:
    nlohmann::json receive(std::chrono::steady_clock::time_point deadline);
    void send(const nlohmann::json& message);
    pid_t pid_ = -1;
    int toBrowser_ = -1, fromBrowser_ = -1;
    std::string buffer_;
    std::string session_;
    int nextId_ = 1;
    std::deque<nlohmann::json> events_;
    std::vector<std::string> urls_;
};

}  // namespace heliograph::test
