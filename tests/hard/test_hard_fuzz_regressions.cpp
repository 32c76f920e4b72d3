// Inputs the fuzzers found (tests/fuzz/regressions): each must give a clean answer, a scene or a
// SceneError for .rt files, a height map or a std::runtime_error for .xpm / .png files.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "hard_support.h"
#include "scene/writer.h"
#include "texture/height_map.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

TEST(HardFuzzRegressions, EveryFoundInputGivesACleanAnswer) {
    const fs::path dir = test::source_dir() / "tests" / "fuzz" / "regressions";
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string bytes = test::slurp(e.path());
        const std::string ext = e.path().extension().string();
        if (ext == ".rt") {
            ++files;
            try {
                const ParsedScene parsed = parse_scene(bytes, e.path().filename().string());
                // What the parser accepts, the writer writes back to the same scene.
                EXPECT_EQ(parse_scene(write_scene(parsed.scene), "written.rt").scene, parsed.scene)
                    << e.path();
            } catch (const SceneError& err) {
                EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos);
            }
        } else if (ext == ".xpm" || ext == ".png") {
            ++files;
            try {
                const HeightMap map = decode_height_map(bytes, e.path().string());
                EXPECT_EQ(map.heights.size(), std::size_t(map.width) * std::size_t(map.height)) << e.path();
            } catch (const std::runtime_error&) {
            }
        }
    }
    std::printf("[ info ] %d fuzz regression inputs\n", files);
}

TEST(HardFuzzRegressions, HugeXpmDimensionsAreARangeErrorNotAnOverflow) {
    // Found by fuzz_height_map: 10020010020000 x 999999 overflowed the texel count (UBSan).
    const std::string bytes =
        test::slurp(test::source_dir() / "tests" / "fuzz" / "regressions" / "fuzz_texel_count_overflow.xpm");
    ASSERT_FALSE(bytes.empty());
    try {
        (void)decode_height_map(bytes, "overflow.xpm");
        ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "height map 'overflow.xpm': line 1: expected at most 67108864 texels, found "
                      "10020010020000x999999"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace rt
