// libFuzzer target for the .rt parser: any input either parses or throws SceneError, and a parsed
// scene survives write -> parse unchanged. Anything else (a crash, another exception, a sanitizer
// report, an endless loop) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/parser.h"
#include "scene/writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    rt::ParsedScene parsed;
    try {
        parsed = rt::parse_scene(text, "fuzz.rt");
    } catch (const rt::SceneError&) {
        return 0;
    }
    // The writer's contract: its text reads back to the same scene.
    const rt::ParsedScene again = rt::parse_scene(rt::write_scene(parsed.scene), "written.rt");
    if (!(again.scene == parsed.scene)) std::abort();
    return 0;
}
