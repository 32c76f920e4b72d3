// The scene doctor (doctor/diagnose.h) on a thread of its own, for the window's large scenes: on a
// million objects one run (the text a save would write, parsed, then checked) takes seconds,
// which the UI thread must not wait for. A request replaces the one not yet started; the UI
// takes the newest result once it is done, and `done` (called on the doctor's thread) wakes it.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "doctor/diagnose.h"
#include "scene/scene.h"

namespace rt {

// What one doctor run reads: the document's file (its text and path) and scene, copied.
struct DoctorRequest {
    std::uint64_t tag = 0;  // the caller's name for this state, returned with its findings
    std::string path, file_text;
    Scene scene;
    DiagnoseSettings settings;
};

struct DoctorResult {
    std::uint64_t tag = 0;
    std::vector<Finding> findings;
};

// The findings of the text a save of `request.scene` would write over `request.file_text`
// (places as in that text); none when it does not parse (a document always does).
std::vector<Finding> run_doctor(const DoctorRequest& request);

class DoctorThread {
public:
    explicit DoctorThread(std::function<void()> done = {});
    ~DoctorThread();
    DoctorThread(const DoctorThread&) = delete;
    DoctorThread& operator=(const DoctorThread&) = delete;

    void request(DoctorRequest request);
    // The result of the newest finished request, if one came since the last call.
    std::optional<DoctorResult> take();

private:
    void work();

    std::function<void()> done_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<DoctorRequest> pending_;
    std::optional<DoctorResult> finished_;
    bool stop_ = false;
    std::thread thread_;  // last: starts once the members above exist
};

}  // namespace rt
