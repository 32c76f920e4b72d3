// The scene doctor on its own thread (document/doctor_thread.h): the findings of a request are
// run_doctor's, a request made while another waits replaces it, and `done` wakes the caller.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "document/doctor_thread.h"
#include "document/document.h"
#include "document/structural_edits.h"
#include "test_support.h"

namespace rt {
namespace {

using namespace std::chrono_literals;

DoctorRequest request_of(const std::string& file, std::uint64_t tag, int width) {
    const SceneDocument doc = open_document(file, RenderSettings{});
    return doctor_request(doc, DiagnoseSettings{.width = width, .height = std::max(1, width * 9 / 16)}, tag);
}

// A document whose elements stand where the file has them hands the doctor their places, and no
// text to write and parse (a million objects: three parses less); the findings are the same.
class DoctorPlaces : public test::TempDirTest {};

TEST_F(DoctorPlaces, KnownPlacesGiveTheFindingsOfTheText) {
    const std::string file = (test::source_dir() / "tests" / "diagnose" / "light_on_surfaces.rt").string();
    SceneDocument doc = open_document(file, RenderSettings{});
    const DiagnoseSettings settings;
    DoctorRequest placed = doctor_request(doc, settings, 1);
    ASSERT_TRUE(placed.places);
    EXPECT_TRUE(placed.file_text.empty());
    const std::vector<FindingGroup> expected = run_doctor(placed);
    ASSERT_EQ(warned_items(expected), 3u);
    placed.places = nullptr;
    placed.file_text = doc.file_text;
    EXPECT_EQ(run_doctor(placed), expected);
    // Once an element is added the places no longer fit: the text a save would write is used.
    SceneItem added;
    ASSERT_EQ(
        apply_change(doc, adding(doc.state.scene, ItemKind::sphere, doc.state.scene.camera, *doc.lit, added)),
        "");
    EXPECT_FALSE(doctor_request(doc, settings, 2).places);
    ASSERT_TRUE(undo(doc));
    EXPECT_FALSE(doctor_request(doc, settings, 3).places);  // conservative: not the file's layout again
    save_document(doc, (dir_ / "saved.rt").string());
    EXPECT_TRUE(doctor_request(doc, settings, 4).places);
}

// The order, made certain: while request 1 runs, 2 and then 3 arrive; 3 replaces 2, which never
// runs, and 3's result replaces 1's.
TEST(DoctorThread, ARequestReplacesTheWaitingOneAndTheNewestResultIsKept) {
    std::mutex m;
    std::condition_variable cv;
    bool release = false;
    int done = 0;
    std::vector<std::uint64_t> ran;
    DoctorThread doctor(
        [&] {
            std::lock_guard lock(m);
            ++done;
            cv.notify_all();
        },
        [&](DoctorRequest r) {
            std::unique_lock lock(m);
            ran.push_back(r.tag);
            cv.notify_all();
            if (r.tag == 1) cv.wait(lock, [&] { return release; });
            return std::vector<FindingGroup>(r.tag);  // as many groups as the tag: tells results apart
        });
    DoctorRequest request;
    request.tag = 1;
    doctor.request(request);
    {
        std::unique_lock lock(m);
        ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return ran.size() == 1; }));
    }
    request.tag = 2;
    doctor.request(request);
    request.tag = 3;
    doctor.request(request);
    EXPECT_TRUE(doctor.busy());
    EXPECT_FALSE(doctor.take());  // nothing finished yet
    {
        std::lock_guard lock(m);
        release = true;
    }
    cv.notify_all();
    {
        std::unique_lock lock(m);
        ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return done == 2; }));
        EXPECT_EQ(ran, (std::vector<std::uint64_t>{1, 3}));
    }
    const std::optional<DoctorResult> r = doctor.take();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->tag, 3u);
    EXPECT_EQ(r->findings.size(), 3u);
    EXPECT_FALSE(doctor.take());
    EXPECT_FALSE(doctor.busy());
}

TEST(DoctorThread, FindsWhatTheDoctorFindsAndKeepsTheNewestRequest) {
    const std::string file = (test::source_dir() / "tests" / "diagnose" / "tiny_object.rt").string();
    const DoctorRequest wide = request_of(file, 1, 1600), narrow = request_of(file, 2, 8);
    const std::vector<FindingGroup> expected = run_doctor(narrow);
    ASSERT_FALSE(expected.empty());  // at 8 pixels wide the cylinder is under a pixel too
    ASSERT_NE(warned_items(run_doctor(wide)), warned_items(expected));

    std::mutex m;
    std::condition_variable cv;
    int done = 0;
    DoctorThread doctor([&] {
        std::lock_guard lock(m);
        ++done;
        cv.notify_all();
    });
    EXPECT_FALSE(doctor.take());
    doctor.request(wide);
    doctor.request(narrow);  // replaces `wide` unless the thread took it already
    std::optional<DoctorResult> last;
    for (;;) {
        {
            std::unique_lock lock(m);
            ASSERT_TRUE(cv.wait_for(lock, 60s, [&] { return done > 0; }));
            done = 0;
        }
        if (std::optional<DoctorResult> r = doctor.take()) last = std::move(r);
        if (last && last->tag == 2) break;
    }
    EXPECT_EQ(last->findings, expected);
    EXPECT_FALSE(doctor.take());  // taken once
}

}  // namespace
}  // namespace rt
