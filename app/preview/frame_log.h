// rt-preview --frame-log: one CSV row per UI frame, for the frame-time benchmark
// (app/bench/preview_frames.sh) and the window tests (the Render section's status of each frame).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace rt {

class FrameLog {
public:
    FrameLog() = default;
    // Opens `path` and writes the header; throws std::runtime_error when it cannot.
    explicit FrameLog(const std::string& path);
    // A frame that began `t_ms` after launch and took `frame_ms` of the UI thread (from handling
    // its events to the buffer swap; waiting for events is not counted), with the status line the
    // Render section showed (ui/render_status.h), quoted. `behind`: how many restarts (edits or
    // camera moves) the image the frame showed trails the job that was current when the frame
    // began, that is the previous frames' input; 0 when it shows that input's image or a newer one.
    void add(double t_ms, double frame_ms, std::uint64_t behind, const std::string& status);
    bool on() const { return file_ != nullptr; }

private:
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
};

}  // namespace rt
