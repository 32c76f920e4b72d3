#include "preview/frame_log.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rt {

FrameLog::FrameLog(const std::string& path) : file_(std::fopen(path.c_str(), "w"), &std::fclose) {
    if (!file_)
        throw std::runtime_error("cannot write the frame log '" + path + "': " + std::strerror(errno));
    std::setvbuf(file_.get(), nullptr, _IOLBF, 0);  // a reader (the benchmark) sees each row at once
    std::fputs("t_ms,frame_ms,behind,status\n", file_.get());
}

void FrameLog::add(double t_ms, double frame_ms, std::uint64_t behind, const std::string& status) {
    if (!file_) return;
    std::string quoted;
    for (const char c : status) quoted += c == '"' ? "\"\"" : std::string(1, c);
    std::fprintf(file_.get(), "%.3f,%.3f,%llu,\"%s\"\n", t_ms, frame_ms,
                 static_cast<unsigned long long>(behind), quoted.c_str());
}

}  // namespace rt
