// The presenter in a headless GL context of this process, with both providers (OSMesa, EGL):
// a partial upload leaves the texture as a full upload of the same frame does, and the
// selection overlay drawn over its box only gives every pixel its class's colour, also when
// the image is scaled up.
#include <gtest/gtest.h>

#ifdef RT_GL_TESTS

#include <random>

#include "present/presenter.h"
#include "present/shader_dir.h"
#include "shot/headless_context.h"

namespace rt {
namespace {

DisplayFrame random_frame(int w, int h, std::uint32_t seed) {
    std::mt19937 random(seed);
    DisplayFrame f;
    f.width = w;
    f.height = h;
    f.generation = 1;
    f.version = seed;
    f.rgba.resize(std::size_t(w) * h);
    for (std::uint32_t& p : f.rgba) p = random() | 0xff000000u;
    return f;
}

Image drawn(const GlApi& gl, Presenter& presenter, int w, int h) {
    presenter.draw(w, h);
    gl.Finish();
    return read_framebuffer(gl, w, h);
}

class PresenterGl : public ::testing::TestWithParam<const char*> {};

TEST_P(PresenterGl, PartialUploadEqualsFullUpload) {
    const int w = 67, h = 45;  // odd sizes: rows are not 4-pixel multiples
    const std::unique_ptr<HeadlessContext> context = open_headless_context(GetParam(), w, h);
    const GlApi& gl = context->gl();
    EXPECT_STREQ(context->provider(), GetParam());
    const std::string shaders = find_shader_dir("");

    const DisplayFrame before = random_frame(w, h, 1);
    DisplayFrame after = before;
    after.version = 2;
    // Changed regions, one reaching past the image's corner (clipped), one of a single pixel.
    after.changed = {{0, 0, 16, 16}, {40, 30, 40, 40}, {20, 5, 1, 1}, {16, 16, 8, 3}};
    std::mt19937 random(3);
    for (const ImageRegion& r : after.changed) {
        for (int y = r.y; y < std::min(r.y + r.height, h); ++y)
            for (int x = r.x; x < std::min(r.x + r.width, w); ++x)
                after.rgba[std::size_t(y) * w + x] = random() | 0xff000000u;
    }

    Presenter partial(gl, shaders);
    ASSERT_TRUE(partial.upload(before));
    ASSERT_TRUE(partial.upload(after));
    EXPECT_FALSE(partial.upload(after));  // the same (generation, version): nothing to send
    const Image partial_image = drawn(gl, partial, w, h);

    DisplayFrame whole = after;
    whole.changed.clear();  // nothing listed: the whole frame goes up
    Presenter full(gl, shaders);
    ASSERT_TRUE(full.upload(before));
    ASSERT_TRUE(full.upload(whole));
    const Image full_image = drawn(gl, full, w, h);
    EXPECT_TRUE(partial_image == full_image);
    EXPECT_TRUE(full_image == to_image(after));  // drawn 1:1: the framebuffer is the frame
    EXPECT_FALSE(partial_image == to_image(before));

    // A region list that misses a change leaves the old pixels there: only the listed ones went up.
    DisplayFrame first_only = after;
    first_only.changed = {after.changed[0]};
    Presenter stale(gl, shaders);
    ASSERT_TRUE(stale.upload(before));
    ASSERT_TRUE(stale.upload(first_only));
    const Image stale_image = drawn(gl, stale, w, h);
    EXPECT_TRUE(std::equal(stale_image.pixel(0, 0), stale_image.pixel(0, 0) + 3, full_image.pixel(0, 0)));
    EXPECT_TRUE(
        std::equal(stale_image.pixel(50, 40), stale_image.pixel(50, 40) + 3, to_image(before).pixel(50, 40)));
}

TEST_P(PresenterGl, OverlayColoursEveryPixelByItsClassWhenScaled) {
    const int w = 40, h = 30, scale = 3;
    const std::unique_ptr<HeadlessContext> context = open_headless_context(GetParam(), w * scale, h * scale);
    const GlApi& gl = context->gl();
    Presenter presenter(gl, find_shader_dir(""));
    const DisplayFrame frame = random_frame(w, h, 5);
    ASSERT_TRUE(presenter.upload(frame));
    std::vector<std::uint8_t> mask(std::size_t(w) * h, 0);
    for (int y = 8; y < 14; ++y)
        for (int x = 11; x < 20; ++x) mask[std::size_t(y) * w + x] = 255;
    presenter.set_selection_mask(w, h, mask.data());
    const SelectionOverlay overlay = make_selection_overlay(w, h, mask.data());
    const Image plain = to_image(frame);
    const int selection[3] = {255, 158, 31};  // shaders/selection.frag's kSelection in 8 bits
    // The outline always; the tint inside only while the pointer hovers the object.
    for (const bool tint : {false, true}) {
        SCOPED_TRACE(tint ? "tinted" : "outlined only");
        presenter.set_selection_tint(tint);
        const Image image = drawn(gl, presenter, w * scale, h * scale);
        for (int y = 0; y < h * scale; ++y) {
            for (int x = 0; x < w * scale; ++x) {
                const std::uint8_t* got = image.pixel(x, y);
                const std::uint8_t* source = plain.pixel(x / scale, y / scale);
                const std::uint8_t c = overlay.classes[std::size_t(y / scale) * w + x / scale];
                const bool tinted = tint && c == kOverlayInside;
                for (int k = 0; k < 3; ++k) {
                    const int expected = tinted ? int(source[k] * 0.75 + selection[k] * 0.25 + 0.5)
                                         : c == kOverlayOutline ? selection[k]
                                                                : source[k];
                    ASSERT_NEAR(got[k], expected, tinted ? 1 : 0) << x << "," << y << " channel " << k;
                }
            }
        }
    }
    presenter.clear_selection_mask();
    EXPECT_TRUE(drawn(gl, presenter, w, h) == plain);
}

INSTANTIATE_TEST_SUITE_P(Providers, PresenterGl, ::testing::Values("osmesa", "egl"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             return std::string(info.param);
                         });

}  // namespace
}  // namespace rt

#endif  // RT_GL_TESTS
