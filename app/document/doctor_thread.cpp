#include "document/doctor_thread.h"

#include "document/document.h"
#include "scene/parser.h"

namespace rt {

std::vector<FindingGroup> run_doctor(const DoctorRequest& request) {
    SceneDocument doc;  // what document_text reads
    doc.path = request.path;
    doc.file_text = request.file_text;
    doc.state.scene = request.scene;
    try {
        return diagnose_grouped(parse_scene(document_text(doc), doc.path), request.settings);
    } catch (const SceneError&) {
        return {};
    }
}

DoctorThread::DoctorThread(std::function<void()> done)
    : done_(std::move(done)), thread_([this] { work(); }) {}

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
        }
        DoctorResult result{request.tag, run_doctor(request)};
        {
            std::lock_guard lock(mutex_);
            finished_ = std::move(result);
        }
        if (done_) done_();
    }
}

}  // namespace rt
