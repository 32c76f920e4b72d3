#include "preview/frame_log.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rt {

FrameLog::FrameLog(const std::string& path) : file_(std::fopen(path.c_str(), "w"), &std::fclose) {
    if (!file_) throw std::runtime_error("cannot write the frame log '" + path + "': " + std::strerror(errno));
    std::setvbuf(file_.get(), nullptr, _IOLBF, 0);  // a reader (the benchmark) sees each row at once
    std::fputs("t_ms,frame_ms\n", file_.get());
}

void FrameLog::add(double t_ms, double frame_ms) {
    if (file_) std::fprintf(file_.get(), "%.3f,%.3f\n", t_ms, frame_ms);
}

}  // namespace rt
