// The Scene panel's warnings: the scene doctor's findings (doctor/diagnose.h) for the document as
// it is now, kept current, on a thread of their own for a large scene (document/doctor_thread.h),
// and listed under the panel's "Warnings" header, each line selecting the element it is about.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "doctor/diagnose.h"
#include "document/doctor_thread.h"
#include "document/document.h"
#include "ui/widget_rects.h"

namespace rt {

// Over this many objects the doctor runs on its own thread, once the document has held still for
// kDoctorDelay (outside rt-shot's deterministic mode).
constexpr std::size_t kBackgroundDoctorObjects = 20000;
constexpr std::chrono::milliseconds kDoctorDelay{300};

struct DoctorPanel {
    // Grouped by kind (at most kExamplesPerGroup examples each, then one line with their count).
    std::vector<FindingGroup> findings;
    DiagnoseSettings computed_for;              // what `findings` were computed with
    std::uint64_t computed_revision = ~0ull;    // the document revision they describe
    std::unique_ptr<DoctorThread> thread;       // started by the first large scene
    std::uint64_t tag = 0;                      // of the newest request
    bool requested = true;                      // the current state's request was made
    std::chrono::steady_clock::time_point due;  // when the current state's request is made
};

// Runs the doctor if the document or the render's size or shadow settings changed, and takes the
// background run's findings when they arrived (`wake` is called on its thread then). On a large
// scene the last findings stay until the new ones arrive. True when the findings changed.
bool update_doctor_panel(DoctorPanel& panel, const SceneDocument& doc, int width, int height,
                         bool deterministic, const std::function<void()>& wake);

// The Scene panel's window title: the warnings' count (groups, and the items they cover when
// more), with "###Scene" keeping the window's identity as it changes.
std::string scene_panel_title(const std::vector<FindingGroup>& findings);

// The warnings under a "Warnings" header (nothing when there are none). True when a line was
// clicked: `selected` is then its element.
bool draw_warnings(const std::vector<FindingGroup>& findings, SceneItem& selected, WidgetRects& rects);

}  // namespace rt
