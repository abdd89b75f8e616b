#include "tests/robustness/cli_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace heliograph::robustness {

std::vector<std::string> RunResult::errLines() const {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < err.size()) {
        std::size_t end = err.find('\n', start);
        if (end == std::string::npos) end = err.size();
        lines.push_back(err.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::filesystem::path heliographBinary() { return HELIOGRAPH_BINARY; }

namespace {

bool underAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#endif
#endif
    return false;
}

// Appends what is readable on `fd` to `into`; false at end of file.
bool drain(int fd, std::string& into) {
    char buf[65536];
    for (;;) {
        ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            into.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n == 0) return false;
        if (errno == EINTR) continue;
        return errno == EAGAIN || errno == EWOULDBLOCK;
    }
}

}  // namespace

RunResult runHeliograph(const std::vector<std::string>& args, std::chrono::seconds timeout,
                        std::uint64_t memoryLimitBytes, const std::filesystem::path& cwd) {
    if (underAddressSanitizer()) memoryLimitBytes = 0;
    int outPipe[2], errPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const std::string binary = heliographBinary().string();
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);

    pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        // Own process group, so a deadline kill also takes any helper it started.
        ::setpgid(0, 0);
        ::dup2(outPipe[1], 1);
        ::dup2(errPipe[1], 2);
        if (memoryLimitBytes) {
            rlimit limit{memoryLimitBytes, memoryLimitBytes};
            ::setrlimit(RLIMIT_AS, &limit);
        }
        int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, 0);
        if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
        ::execv(binary.c_str(), argv.data());
        ::_exit(127);
    }
    ::setpgid(pid, pid);
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    ::fcntl(outPipe[0], F_SETFL, O_NONBLOCK);
    ::fcntl(errPipe[0], F_SETFL, O_NONBLOCK);

    RunResult r;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool outOpen = true, errOpen = true;
    while (outOpen || errOpen) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            r.timedOut = true;
            ::kill(-pid, SIGKILL);
            ::kill(pid, SIGKILL);
            break;
        }
        pollfd fds[2];
        int n = 0;
        if (outOpen) fds[n++] = {outPipe[0], POLLIN, 0};
        if (errOpen) fds[n++] = {errPipe[0], POLLIN, 0};
        int ready = ::poll(fds, n, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (ready < 0 && errno != EINTR) break;
        for (int i = 0; i < n; ++i) {
            if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            bool isOut = fds[i].fd == outPipe[0];
            if (!drain(fds[i].fd, isOut ? r.out : r.err)) (isOut ? outOpen : errOpen) = false;
        }
    }
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(wstatus) && !r.timedOut) r.status = WEXITSTATUS(wstatus);
    if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
    return r;
}

std::string describe(const RunResult& r) {
    auto shorten = [](const std::string& s) { return s.size() > 2000 ? s.substr(0, 2000) + "..." : s; };
    std::string d = "status " + std::to_string(r.status);
    if (r.signal) d += ", signal " + std::to_string(r.signal);
    if (r.timedOut) d += ", TIMED OUT";
    d += "\n--- stdout ---\n" + shorten(r.out) + "\n--- stderr ---\n" + shorten(r.err);
    return d;
}

}  // namespace heliograph::robustness
