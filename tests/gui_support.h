// Child processes and a private X server for the tests that run rt-preview's real window.
#pragma once

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.h"

namespace rt::test {

namespace gui_fs = std::filesystem;
using namespace std::chrono_literals;

struct Env {
    std::vector<std::pair<std::string, std::string>> set;
    std::vector<std::string> unset;
};

struct ChildRun {
    int exit_code = -1;  // -1: killed or did not exit normally
    bool timed_out = false;
    std::string out, err;
};

// Starts `args` in `cwd` with stdout/stderr to files there; returns its pid.
inline pid_t spawn(const std::vector<std::string>& args, const gui_fs::path& cwd, const Env& env,
                   const gui_fs::path& out, const gui_fs::path& err) {
    const pid_t pid = fork();
    if (pid != 0) return pid;
    // The child: only async-signal-safe work would be strictly correct after fork in a threaded
    // process, but gtest runs this single-threaded.
    if (chdir(cwd.c_str()) != 0) _exit(127);
    for (const auto& [k, v] : env.set) setenv(k.c_str(), v.c_str(), 1);
    for (const auto& k : env.unset) unsetenv(k.c_str());
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(127);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
}

// Runs to completion, killing it (and failing the run) after `timeout`.
inline ChildRun run(const std::vector<std::string>& args, const gui_fs::path& cwd, const Env& env,
                    std::chrono::seconds timeout) {
    const gui_fs::path out = cwd / "stdout.txt", err = cwd / "stderr.txt";
    const pid_t pid = spawn(args, cwd, env, out, err);
    ChildRun r;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(20ms);
    }
    if (!r.timed_out && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

inline bool on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        if (!dir.empty() && access((gui_fs::path(dir) / name).c_str(), X_OK) == 0) return true;
    }
    return false;
}

// ":N" (built with snprintf: GCC 12 gives a false -Wrestrict for ":" + std::to_string(n)).
inline std::string display_name(int n) {
    char name[16];
    std::snprintf(name, sizeof name, ":%d", n);
    return name;
}

inline bool accepts_connections(int display) {
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0) return false;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "/tmp/.X11-unix/X%d", display);
    const bool ok = connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
    close(fd);
    return ok;
}

// A private X server for one test: the first display number with no lock file that comes up.
class Xvfb {
public:
    explicit Xvfb(const gui_fs::path& dir) {
        for (int n = 90 + int(getpid() % 50); n < 400 && display_ < 0; ++n) {
            if (gui_fs::exists("/tmp/.X" + std::to_string(n) + "-lock") || accepts_connections(n)) continue;
            // -noreset: the server keeps its resources (Xft.dpi) when the last client goes.
            pid_ = spawn(
                {"Xvfb", display_name(n), "-screen", "0", "1280x800x24", "-nolisten", "tcp", "-noreset"}, dir,
                {}, dir / "xvfb.out", dir / "xvfb.err");
            const auto deadline = std::chrono::steady_clock::now() + 10s;
            int status = 0;
            while (std::chrono::steady_clock::now() < deadline) {
                if (accepts_connections(n)) {
                    display_ = n;
                    break;
                }
                if (waitpid(pid_, &status, WNOHANG) == pid_) break;  // lost a race for n: try the next
                std::this_thread::sleep_for(20ms);
            }
            if (display_ < 0) stop();
        }
    }
    ~Xvfb() { stop(); }
    int display() const { return display_; }

private:
    void stop() {
        if (pid_ <= 0) return;
        kill(pid_, SIGTERM);
        int status = 0;
        waitpid(pid_, &status, 0);
        pid_ = -1;
    }
    pid_t pid_ = -1;
    int display_ = -1;
};

}  // namespace rt::test
