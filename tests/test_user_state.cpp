// rt-preview's per-user state: where it lives (the XDG state folder), the one-time move from the
// old config folder, and the render settings restored at the next launch.
#include <gtest/gtest.h>

#include <fstream>

#include "document/scene_file.h"
#include "document/user_state.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

TEST(UserState, LivesInTheXdgStateFolder) {
    EXPECT_EQ(state_folder({"/x/state", "/x/cfg", "/home/u"}), "/x/state/rtpreview");
    EXPECT_EQ(state_folder({nullptr, "/x/cfg", "/home/u"}), "/home/u/.local/state/rtpreview");
    EXPECT_EQ(state_folder({"relative", nullptr, "/home/u"}), "/home/u/.local/state/rtpreview");  // ignored
    EXPECT_EQ(state_folder({nullptr, nullptr, nullptr}), "");
    EXPECT_EQ(state_folder({"", nullptr, "relative"}), "");
    EXPECT_EQ(state_file("", "imgui.ini"), "");
    EXPECT_EQ(state_file("/x/state/rtpreview", "imgui.ini"), "/x/state/rtpreview/imgui.ini");
}

class UserStateFiles : public test::TempDirTest {};

TEST_F(UserStateFiles, OldConfigFilesMoveOnceAndNeverOverwrite) {
    const fs::path config = dir_ / "config" / "rtpreview";
    fs::create_directories(config);
    std::ofstream(config / "imgui.ini") << "[Window][Scene]\n";
    std::ofstream(config / "recent.txt") << "/a.rt\n";
    const std::string state = (dir_ / "state").string(), config_home = (dir_ / "config").string();
    const StateEnvironment env{state.c_str(), config_home.c_str(), nullptr};

    const std::string folder = prepare_state_folder(env);
    EXPECT_EQ(folder, (dir_ / "state" / "rtpreview").string());
    EXPECT_EQ(test::slurp(fs::path(folder) / "imgui.ini"), "[Window][Scene]\n");
    EXPECT_EQ(test::slurp(fs::path(folder) / "recent.txt"), "/a.rt\n");
    EXPECT_FALSE(fs::exists(config));  // emptied, so removed

    // A file the state folder already has is kept; the old one stays where it is.
    fs::create_directories(config);
    std::ofstream(config / "imgui.ini") << "old\n";
    prepare_state_folder(env);
    EXPECT_EQ(test::slurp(fs::path(folder) / "imgui.ini"), "[Window][Scene]\n");
    EXPECT_EQ(test::slurp(config / "imgui.ini"), "old\n");
}

TEST_F(UserStateFiles, RenderSettingsRoundTripAndBadLinesAreIgnored) {
    RenderSettings s;
    s.samples = 37;
    s.radius = 1.25;
    s.bias = 0.00031;
    s.sampler = Sampler::hammersley;
    s.adaptive = true;
    s.error_target = 0.75;
    s.brightness = 0.8;
    s.width = 99;  // the window's: not kept
    const std::string file = (dir_ / "settings.txt").string();
    save_render_settings(file, s);
    EXPECT_EQ(test::slurp(file),
              "samples=37\nradius=1.25\nbias=0.00031\nsampler=hammersley\nadaptive=on\nerror-target=0.75\n"
              "brightness=0.8\n");

    RenderSettings back;
    load_render_settings(file, back);
    s.width = RenderSettings{}.width;
    EXPECT_EQ(back, s);

    save_text_atomic(file,
                     "samples=0\nradius=2\nwidth=5\nambient=1\nnonsense\nsampler=halton\nadaptive=maybe\n");
    RenderSettings partial;
    load_render_settings(file, partial);
    RenderSettings expected;
    expected.radius = 2;  // the one valid render setting the panel keeps
    EXPECT_EQ(partial, expected);
    load_render_settings((dir_ / "missing.txt").string(), partial);  // no file: unchanged
    EXPECT_EQ(partial, expected);
}

}  // namespace
}  // namespace rt
