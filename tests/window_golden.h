// Goldens of rt-shot's window images. Images with panels have one golden per ImGui minor version
// (tests/golden/imgui-MAJOR.MINOR/): each ImGui release rasterises text and places grabs a pixel
// or so differently, while the ray-traced part is the same everywhere (tests that show panels
// also check it exactly against a render without them). Images without panels have one golden
// (tests/golden/). Metric: at most 0.5% of the pixels may differ and no channel by more than 24
// levels (exact with the Mesa and libstb that made them; the margin covers a glyph or silhouette
// pixel under another rasteriser build). Re-bless after an intended change, on each ImGui version:
//   RT_BLESS_GOLDENS=1 ./build/rt-tests --gtest_filter='Shot*.Golden*'
// and look at the files.
#pragma once
#ifdef RT_IMGUI_VERSION  // builds with the GUI only

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "image/image.h"
#include "test_support.h"

namespace rt::test {

enum class Panels { shown, none };

// RT_IMGUI_VERSION is the ImGui package's version ("1.86", "1.90.1"), given by CMakeLists.txt.
inline std::string imgui_minor_version() {
    const std::string v = RT_IMGUI_VERSION;
    const std::size_t first = v.find('.'), second = v.find('.', first + 1);
    return v.substr(0, second);
}

inline void expect_window_golden(const Image& actual, const std::string& name, Panels panels) {
    namespace fs = std::filesystem;
    fs::path folder = source_dir() / "tests" / "golden";
    if (panels == Panels::shown) folder /= "imgui-" + imgui_minor_version();
    const fs::path golden = folder / (name + ".png");
    if (std::getenv("RT_BLESS_GOLDENS")) {
        fs::create_directories(folder);
        write_png_atomic(golden.string(), actual);
        GTEST_SKIP() << "blessed " << golden;
    }
    if (!fs::exists(golden))
        GTEST_SKIP() << "no golden of the panels for ImGui " << imgui_minor_version() << " (" << golden
                     << "): bless them with RT_BLESS_GOLDENS=1 on this version and look at them";
    const ImageDiff d = compare_images(actual, read_png(golden.string()));
    EXPECT_LE(d.differing_pixels, long(actual.width) * actual.height / 200) << name;
    EXPECT_LE(d.max_diff, 24) << name;
    if (d.differing_pixels > 0) {
        const fs::path kept = fs::temp_directory_path() / (name + "-actual.png");
        write_png_atomic(kept.string(), actual);
        std::cerr << name << ": " << d.differing_pixels << " pixels differ (max " << d.max_diff << "); wrote "
                  << kept << "\n";
    }
}

}  // namespace rt::test

#endif  // RT_IMGUI_VERSION
