#include "document/doctor_thread.h"

#include <malloc.h>

#include "document/document.h"
#include "scene/parser.h"

namespace rt {

DoctorRequest doctor_request(const SceneDocument& doc, const DiagnoseSettings& settings, std::uint64_t tag) {
    const bool placed = doc.file_places && doc.layout_revision == doc.file_layout_revision;
    return {tag,
            doc.path,
            placed ? std::string() : doc.file_text,
            doc.state.scene,
            settings,
            placed ? doc.file_places : nullptr};
}

std::vector<FindingGroup> run_doctor(DoctorRequest request) {
    try {
        if (request.places) {
            ParsedScene parsed;
            parsed.scene = std::move(request.scene);
            parsed.places = *request.places;
            return diagnose_grouped(parsed, request.settings);
        }
        SceneDocument doc;  // what document_text reads
        doc.path = std::move(request.path);
        doc.file_text = std::move(request.file_text);
        doc.state.scene = std::move(request.scene);
        const std::string text = document_text(doc);
        doc = {};
        return diagnose_grouped(parse_scene(text, request.path), request.settings);
    } catch (const SceneError&) {
        return {};
    }
}

void release_free_memory() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

DoctorThread::DoctorThread(std::function<void()> done, Run run)
    : done_(std::move(done)), run_(std::move(run)), thread_([this] { work(); }) {}

DoctorThread::~DoctorThread() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void DoctorThread::request(DoctorRequest request) {
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(request);
    }
    wake_.notify_all();
}

bool DoctorThread::busy() {
    std::lock_guard lock(mutex_);
    return running_ || pending_;
}

std::optional<DoctorResult> DoctorThread::take() {
    std::lock_guard lock(mutex_);
    std::optional<DoctorResult> out = std::move(finished_);
    finished_.reset();
    return out;
}

void DoctorThread::work() {
    for (;;) {
        DoctorRequest request;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_; });
            if (stop_) return;
            request = std::move(*pending_);
            pending_.reset();
            running_ = true;
        }
        const std::uint64_t tag = request.tag;
        DoctorResult result{tag, run_(std::move(request))};
        // The run's copy of the scene and its parses (hundreds of MB at a million objects) are
        // gone: give their pages back, or the window keeps them for good.
        release_free_memory();
        {
            std::lock_guard lock(mutex_);
            finished_ = std::move(result);
            running_ = false;
        }
        if (done_) done_();
    }
}

}  // namespace rt
