// The scene doctor (doctor/diagnose.h) on a thread of its own, for the window's large scenes: on a
// million objects one run (the text a save would write, parsed, then checked) takes seconds,
// which the UI thread must not wait for. A request replaces the one not yet started; the UI
// takes the newest result once it is done, and `done` (called on the doctor's thread) wakes it.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "doctor/diagnose.h"
#include "scene/scene.h"

namespace rt {

// What one doctor run reads: the document's scene, copied, and where its elements stand in the
// text a save would write: `places` when the document knows them (its elements stand where the
// file has them), else the file's path and text to write that text from.
struct DoctorRequest {
    std::uint64_t tag = 0;  // the caller's name for this state, returned with its findings
    std::string path, file_text;
    Scene scene;
    DiagnoseSettings settings;
    std::shared_ptr<const ScenePlaces> places;
};

struct SceneDocument;
// The request for the document as it is now: at a million objects, a copy of the scene and no
// text when the places are known, else the scene and the file's text.
DoctorRequest doctor_request(const SceneDocument& doc, const DiagnoseSettings& settings, std::uint64_t tag);

struct DoctorResult {
    std::uint64_t tag = 0;
    std::vector<FindingGroup> findings;
};

// The findings of `request.scene` with the places of the text a save would write (`places`, or
// those of that text written over `request.file_text`), grouped (diagnose_grouped); none when it
// does not parse (a document always does).
std::vector<FindingGroup> run_doctor(DoctorRequest request);

// Returns the free pages of every malloc arena to the system (glibc's malloc_trim; nothing
// elsewhere). Big transient work (a doctor run, a merge) leaves freed blocks below the heap's top,
// which glibc does not give back by itself.
void release_free_memory();

class DoctorThread {
public:
    // `run` is what a request runs (tests give their own, to hold a run while requests arrive).
    using Run = std::function<std::vector<FindingGroup>(DoctorRequest)>;
    explicit DoctorThread(std::function<void()> done = {}, Run run = run_doctor);
    ~DoctorThread();
    DoctorThread(const DoctorThread&) = delete;
    DoctorThread& operator=(const DoctorThread&) = delete;

    void request(DoctorRequest request);
    // A request waits or runs: a new one would hold a second copy of the scene meanwhile.
    bool busy();
    // The result of the newest finished request, if one came since the last call.
    std::optional<DoctorResult> take();

private:
    void work();

    std::function<void()> done_;
    Run run_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<DoctorRequest> pending_;
    std::optional<DoctorResult> finished_;
    bool running_ = false;
    bool stop_ = false;
    std::thread thread_;  // last: starts once the members above exist
};

}  // namespace rt
