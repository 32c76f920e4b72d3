// The layers of docs/architecture.md, checked: every #include of every file under core/ and app/
// names a folder its own folder may use. core/ is layered bottom to top (a layer uses only those
// below it), and no core file includes GL, GLFW, EGL, OSMesa, ImGui or Embree.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

// What each folder may include besides itself and the standard library: other folders of the
// project ("core/scene", "app/ui") and system headers by their first path part ("imgui.h",
// "GL"). Bottom to top within core/.
const std::map<std::string, std::set<std::string>>& layer_rules() {
    static const std::map<std::string, std::set<std::string>> rules = [] {
        std::map<std::string, std::set<std::string>> r;
        std::set<std::string> below;
        for (const char* layer :
             {"base", "image", "scene", "geometry", "texture", "accel", "lighting", "render", "doctor"}) {
            r[std::string("core/") + layer] = below;
            below.insert(std::string("core/") + layer);
        }
        const std::set<std::string> core = below;
        auto with = [&](std::set<std::string> extra) {
            extra.insert(core.begin(), core.end());
            return extra;
        };
        r["app/cli"] = core;
        r["app/document"] = core;
        r["app/render"] = with({"app/cli"});
        r["app/bench"] = with({"app/cli", "embree3", "benchmark"});
        r["app/present"] = with({"app/cli", "GL", "imgui.h"});
        r["app/ui"] = with({"app/document", "imgui.h", "imgui_internal.h"});
        r["app/preview"] = with({"app/cli", "app/document", "app/present", "app/ui", "GLFW", "imgui.h"});
        r["app/shot"] = with({"app/cli", "app/document", "app/present", "app/ui", "EGL", "GL", "imgui.h"});
        return r;
    }();
    return rules;
}

// Headers that are neither the standard library's nor ours: a core file never includes them, an
// app folder only where its rule names them.
const std::set<std::string> kLibraries = {"GL",      "GLFW",     "EGL", "imgui.h", "imgui_internal.h",
                                          "embree3", "benchmark"};

// The violations in the tree under `top`: "FILE:LINE: FOLDER includes WHAT".
std::vector<std::string> layer_violations(const fs::path& top) {
    static const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    std::vector<std::string> found;
    for (const auto& [folder, allowed] : layer_rules()) {
        if (!fs::is_directory(top / folder)) continue;
        const std::string part = folder.substr(0, folder.find('/'));  // "core" or "app"
        for (const auto& entry : fs::directory_iterator(top / folder)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".h" && ext != ".cpp") continue;
            std::ifstream in(entry.path());
            int number = 0;
            for (std::string line; std::getline(in, line);) {
                ++number;
                std::smatch m;
                if (!std::regex_search(line, m, include)) continue;
                const std::string path = m[2], head = path.substr(0, path.find('/'));
                std::string target;
                if (m[1] == "\"" && path.find('/') != std::string::npos) {
                    target = fs::is_directory(top / "core" / head) ? "core/" + head : part + "/" + head;
                } else if (m[1] == "<" && kLibraries.count(head)) {
                    target = head;
                } else {
                    continue;  // the standard library, a system header, or a file of the same folder
                }
                if (target == folder || allowed.count(target)) continue;
                found.push_back(fs::relative(entry.path(), top).string() + ":" + std::to_string(number) +
                                ": " + folder + " includes " + path);
            }
        }
    }
    return found;
}

TEST(Layers, EveryIncludeFollowsTheLayerTable) {
    for (const std::string& v : layer_violations(test::source_dir())) ADD_FAILURE() << v;
}

// The check itself: a tree with one include of each kind it must refuse.
TEST(Layers, UpwardAndForeignIncludesAreFound) {
    const fs::path top = fs::temp_directory_path() / ("rt-layers-" + std::to_string(::getpid()));
    fs::remove_all(top);
    fs::create_directories(top / "core" / "scene");
    fs::create_directories(top / "core" / "render");
    fs::create_directories(top / "app" / "document");
    std::ofstream(top / "core" / "scene" / "a.h") << "#include <vector>\n#include \"scene/b.h\"\n"
                                                  << "#include \"render/camera.h\"\n#include <imgui.h>\n";
    std::ofstream(top / "core" / "render" / "camera.h") << "#include \"scene/a.h\"\n";
    std::ofstream(top / "app" / "document" / "d.cpp")
        << "#include \"scene/a.h\"\n  #  include \"ui/editor.h\"\n";
    const std::vector<std::string> v = layer_violations(top);
    fs::remove_all(top);
    EXPECT_EQ(v, (std::vector<std::string>{"app/document/d.cpp:2: app/document includes ui/editor.h",
                                           "core/scene/a.h:3: core/scene includes render/camera.h",
                                           "core/scene/a.h:4: core/scene includes imgui.h"}));
}

}  // namespace
}  // namespace rt
