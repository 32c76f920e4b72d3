// The window's layout without a window: where the panels and the viewport go at every size, that
// a narrow window keeps an image, the saved layout's sanitising, and the keys' shortcuts.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "preview/keys.h"
#include "ui/layout.h"

namespace rt {
namespace {

TEST(Layout, PanelsDockAtTheEdgesAndTheImageFillsTheRest) {
    const Layout l;
    const LayoutFrame f = arrange(l, 1280, 720, 1.0f, true);
    EXPECT_TRUE(f.left_open);
    EXPECT_TRUE(f.right_open);
    EXPECT_EQ(f.left, 280.0f);
    EXPECT_EQ(f.right, 300.0f);
    EXPECT_EQ(f.viewport, (PixelRect{280, 0, 700, 720}));
    // Without a right panel (rt-shot's default) and with the UI hidden (Tab).
    EXPECT_EQ(arrange(l, 1280, 720, 1.0f, false).viewport, (PixelRect{280, 0, 1000, 720}));
    Layout hidden;
    hidden.ui_hidden = true;
    EXPECT_EQ(arrange(hidden, 1280, 720, 1.0f, true).viewport, (PixelRect{0, 0, 1280, 720}));
    // Collapsed panels are strips; the content scale widens everything.
    Layout strips;
    strips.left.collapsed = strips.right.collapsed = true;
    EXPECT_EQ(arrange(strips, 1280, 720, 1.0f, true).viewport, (PixelRect{24, 0, 1232, 720}));
    EXPECT_EQ(arrange(l, 2560, 1440, 2.0f, true).viewport, (PixelRect{560, 0, 1400, 1440}));
}

// The image keeps at least a third of the window (and 240 pixels): the panels shrink each other
// first (the one expanded or resized earlier gives way first), then collapse; the strips go last.
TEST(Layout, ANarrowWindowStillShowsTheImage) {
    Layout l;
    const LayoutFrame f800 = arrange(l, 800, 450, 1.0f, true);
    EXPECT_TRUE(f800.left_open);  // the left panel was not resized last: it shrinks first
    EXPECT_TRUE(f800.right_open);
    EXPECT_EQ(f800.left, 220.0f);  // as far as the image needs (35 % of 800)
    EXPECT_EQ(f800.viewport, (PixelRect{220, 0, 280, 450}));
    l.left_last = true;  // the user resized the Controls panel last
    const LayoutFrame mine = arrange(l, 800, 450, 1.0f, true);
    EXPECT_TRUE(mine.left_open);
    EXPECT_TRUE(mine.right_open);
    EXPECT_EQ(mine.right, 240.0f);
    EXPECT_EQ(mine.viewport, (PixelRect{280, 0, 280, 450}));
    // Both at their minimum and still no room: the earlier one collapses, the other gets its
    // width back as far as it fits.
    const LayoutFrame f620 = arrange(Layout{}, 620, 450, 1.0f, true);
    EXPECT_FALSE(f620.left_open);
    EXPECT_TRUE(f620.right_open);
    EXPECT_EQ(f620.viewport, (PixelRect{24, 0, 296, 450}));  // 620 - 24 - 300 keeps 35 %
    // Widening one panel shrinks the other to its minimum, and no further: both stay open.
    Layout wide;
    wide.left.width = 600;
    wide.left_last = true;
    const LayoutFrame w1280 = arrange(wide, 1280, 720, 1.0f, true);
    EXPECT_TRUE(w1280.right_open);
    EXPECT_EQ(w1280.right, 232.0f);
    EXPECT_EQ(w1280.viewport, (PixelRect{600, 0, 448, 720}));
    EXPECT_EQ(w1280.left_max, 1280.0f - 448.0f - 200.0f);  // where the drag stops
    wide.left.width = 900;                                 // a saved width wider than that
    EXPECT_EQ(arrange(wide, 1280, 720, 1.0f, true).viewport, (PixelRect{632, 0, 448, 720}));
    // A collapse forced by the window's width is not the layout's: a wider window opens it again.
    EXPECT_FALSE(l.left.collapsed);
    EXPECT_TRUE(arrange(Layout{}, 1280, 720, 1.0f, true).left_open);

    const LayoutFrame f320 = arrange(Layout{}, 320, 200, 1.0f, true);
    EXPECT_FALSE(f320.left_open);
    EXPECT_FALSE(f320.right_open);
    EXPECT_EQ(f320.viewport, (PixelRect{24, 0, 272, 200}));
    const LayoutFrame tiny = arrange(Layout{}, 40, 30, 1.0f, true);
    EXPECT_EQ(tiny.viewport, (PixelRect{0, 0, 40, 30}));  // no room even for the strips
    EXPECT_EQ(arrange(Layout{}, 1, 1, 1.0f, true).viewport, (PixelRect{0, 0, 1, 1}));
    EXPECT_EQ(arrange(Layout{}, 0, 0, 1.0f, true).viewport, (PixelRect{0, 0, 1, 1}));

    // Every size from 1 to 2000 pixels: the panels stay inside and never cover the viewport.
    for (int w = 1; w <= 2000; w += 7) {
        const LayoutFrame f = arrange(Layout{}, w, 300, 1.0f, true);
        EXPECT_GE(f.viewport.x, int(f.left) - 1) << w;
        EXPECT_LE(f.viewport.x + f.viewport.width, std::max(w, 1) - int(f.right) + 1) << w;
        EXPECT_GE(f.viewport.width, 1) << w;
        if (w >= 240) {
            EXPECT_GE(f.viewport.width, std::min(240, w - 48)) << w;
        }
    }
}

TEST(Layout, TheSavedLayoutRoundTripsAndBadValuesAreSanitised) {
    Layout l;
    l.left.width = 333;
    l.right.collapsed = true;
    l.ui_hidden = true;
    Layout back;
    read_layout(layout_text(l), back);
    EXPECT_EQ(back.left, l.left);
    EXPECT_EQ(back.right, l.right);
    EXPECT_EQ(back.ui_hidden, true);

    Layout bad;
    read_layout("left_width=-5\nright_width=1e30\nleft_collapsed=x\nnonsense\nright_width=nan\n", bad);
    EXPECT_EQ(bad.left.width, kMinPanelWidth);
    EXPECT_EQ(bad.right.width, kMaxPanelWidth);
    EXPECT_FALSE(bad.left.collapsed);
    // However wide a saved panel, the window keeps its image.
    EXPECT_GE(arrange(bad, 1280, 720, 1.0f, true).viewport.width, 448);
}

// Shortcuts by the printed character (the window maps a key to the character it prints first).
TEST(Keys, ShortcutsFollowThePrintedCharacterAndChordsNeverFly) {
    EXPECT_EQ(key_action(GLFW_KEY_Z, GLFW_MOD_CONTROL).shortcut, Shortcut::undo);
    EXPECT_EQ(key_action(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT).shortcut, Shortcut::redo);
    EXPECT_EQ(key_action(GLFW_KEY_Y, GLFW_MOD_CONTROL).shortcut, Shortcut::redo);
    EXPECT_EQ(key_action(GLFW_KEY_S, GLFW_MOD_CONTROL).shortcut, Shortcut::save);
    EXPECT_EQ(key_action(GLFW_KEY_Q, GLFW_MOD_CONTROL).window, WindowAction::close);
    EXPECT_EQ(key_action(GLFW_KEY_DELETE, 0).shortcut, Shortcut::remove);
    EXPECT_EQ(key_action(GLFW_KEY_ESCAPE, 0).shortcut, Shortcut::clear_selection);
    EXPECT_EQ(key_action(GLFW_KEY_TAB, 0).shortcut, Shortcut::toggle_ui);
    EXPECT_EQ(key_action(GLFW_KEY_R, 0).window, WindowAction::reset_camera);
    EXPECT_EQ(key_action(GLFW_KEY_P, 0).window, WindowAction::screenshot);
    // Plain keys do nothing in a chord, and letters alone are not shortcuts.
    EXPECT_FALSE(key_action(GLFW_KEY_R, GLFW_MOD_CONTROL).window);
    EXPECT_FALSE(key_action(GLFW_KEY_TAB, GLFW_MOD_ALT).shortcut);
    EXPECT_FALSE(key_action(GLFW_KEY_Z, 0).shortcut);
    EXPECT_FALSE(key_action(GLFW_KEY_S, 0).shortcut);
    EXPECT_FALSE(key_action(GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_ALT).shortcut);
}

}  // namespace
}  // namespace rt
