// PNG round trips, atomic writing and the image metrics.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

// A fresh folder per test, removed afterwards.
class ImageFiles : public rt::test::TempDirTest {
protected:
    std::string file(const std::string& name) const { return (dir_ / name).string(); }

    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
};

rt::Image gradient(int w, int h, int seed) {
    rt::Image image(w, h);
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = std::uint8_t((i * 37 + seed) % 256);
    return image;
}

template <typename F>
std::string error_of(F f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no exception)";
}

mode_t process_umask() {
    mode_t mask = umask(0);
    umask(mask);
    return mask;
}

}  // namespace

TEST_F(ImageFiles, PngRoundTripIsExact) {
    const rt::Image image = gradient(7, 5, 3);
    rt::write_png_atomic(file("a.png"), image);
    EXPECT_EQ(rt::read_png(file("a.png")), image);
    EXPECT_EQ(listing(), std::vector<std::string>{"a.png"});
}

TEST_F(ImageFiles, WrittenFileHasMode0644UnderUmask) {
    rt::write_png_atomic(file("a.png"), gradient(2, 2, 0));
    struct stat st {};
    ASSERT_EQ(stat(file("a.png").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644 & ~process_umask());
}

TEST_F(ImageFiles, WritingOverAnExistingFileReplacesIt) {
    {
        std::ofstream old(file("a.png"));
        old << "old contents, not a PNG";
    }
    rt::write_png_atomic(file("a.png"), gradient(3, 3, 1));
    const rt::Image second = gradient(4, 2, 9);
    rt::write_png_atomic(file("a.png"), second);
    EXPECT_EQ(rt::read_png(file("a.png")), second);
    EXPECT_EQ(listing(), std::vector<std::string>{"a.png"});
}

TEST_F(ImageFiles, WriteIntoMissingFolderThrowsAndLeavesNothing) {
    const std::string path = file("missing/out.png");
    const std::string message = error_of([&] { rt::write_png_atomic(path, gradient(2, 2, 0)); });
    EXPECT_NE(message.find("cannot write image '" + path + "': "), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(file("missing")));
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageFiles, FailedRenameRemovesTheTemporary) {
    // rename() of a file over a non-empty directory fails after the temporary was fully written.
    fs::create_directory(file("target.png"));
    std::ofstream(file("target.png/keep")) << "x";
    const std::string message =
        error_of([&] { rt::write_png_atomic(file("target.png"), gradient(2, 2, 0)); });
    EXPECT_NE(message.find("cannot write image '" + file("target.png") + "': rename: "), std::string::npos)
        << message;
    EXPECT_EQ(listing(), std::vector<std::string>{"target.png"});
}

TEST_F(ImageFiles, InvalidImageIsRejectedBeforeCreatingFiles) {
    rt::Image broken(2, 2);
    broken.rgb.pop_back();
    EXPECT_THROW(rt::write_png_atomic(file("a.png"), broken), std::runtime_error);
    EXPECT_THROW(rt::write_png_atomic(file("b.png"), rt::Image()), std::runtime_error);
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageFiles, ReadPngConvertsGreyAndAlphaToRgb) {
    const unsigned char grey[] = {0, 128, 255, 7};
    ASSERT_NE(stbi_write_png(file("grey.png").c_str(), 2, 2, 1, grey, 2), 0);
    rt::Image expected(2, 2);
    expected.rgb = {0, 0, 0, 128, 128, 128, 255, 255, 255, 7, 7, 7};
    EXPECT_EQ(rt::read_png(file("grey.png")), expected);

    const unsigned char rgba[] = {10, 20, 30, 0, 40, 50, 60, 255};
    ASSERT_NE(stbi_write_png(file("rgba.png").c_str(), 2, 1, 4, rgba, 8), 0);
    rt::Image expected_rgb(2, 1);
    expected_rgb.rgb = {10, 20, 30, 40, 50, 60};
    EXPECT_EQ(rt::read_png(file("rgba.png")), expected_rgb);
}

TEST_F(ImageFiles, ReadPngErrorsNameThePath) {
    const std::string missing = file("nope.png");
    EXPECT_NE(error_of([&] { rt::read_png(missing); }).find("cannot read PNG '" + missing + "': "),
              std::string::npos);
    std::ofstream(file("text.png")) << "this is not an image";
    const std::string message = error_of([&] { rt::read_png(file("text.png")); });
    EXPECT_NE(message.find("'" + file("text.png") + "'"), std::string::npos) << message;
}

TEST(CompareImages, IdenticalImages) {
    const rt::Image a = gradient(3, 2, 5);
    const rt::ImageDiff d = rt::compare_images(a, a);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.psnr, std::numeric_limits<double>::infinity());
    EXPECT_EQ(d.max_diff, 0);
    EXPECT_EQ(d.mean_diff, 0.0);
    EXPECT_EQ(d.differing_pixels, 0);
}

TEST(CompareImages, SmallHandMadeDifference) {
    rt::Image a(2, 1), b(2, 1);
    a.rgb = {0, 0, 0, 10, 20, 30};
    b.rgb = {0, 0, 0, 13, 20, 26};  // differences 0 0 0 3 0 4
    const rt::ImageDiff d = rt::compare_images(a, b);
    EXPECT_DOUBLE_EQ(d.rmse, std::sqrt(25.0 / 6.0));
    EXPECT_DOUBLE_EQ(d.psnr, 20.0 * std::log10(255.0 / std::sqrt(25.0 / 6.0)));
    EXPECT_EQ(d.max_diff, 4);
    EXPECT_DOUBLE_EQ(d.mean_diff, 7.0 / 6.0);
    EXPECT_EQ(d.differing_pixels, 1);
    EXPECT_DOUBLE_EQ(rt::compare_images(b, a).rmse, d.rmse);  // symmetric
}

TEST(CompareImages, BlackAgainstWhite) {
    rt::Image black(2, 2), white(2, 2);
    white.rgb.assign(white.rgb.size(), 255);
    const rt::ImageDiff d = rt::compare_images(black, white);
    EXPECT_DOUBLE_EQ(d.rmse, 255.0);
    EXPECT_DOUBLE_EQ(d.psnr, 0.0);
    EXPECT_EQ(d.max_diff, 255);
    EXPECT_DOUBLE_EQ(d.mean_diff, 255.0);
    EXPECT_EQ(d.differing_pixels, 4);
}

TEST(CompareImages, SizeMismatchThrows) {
    EXPECT_THROW(rt::compare_images(rt::Image(2, 3), rt::Image(3, 2)), std::invalid_argument);
    EXPECT_THROW(rt::compare_images(rt::Image(2, 2), rt::Image(2, 1)), std::invalid_argument);
}
