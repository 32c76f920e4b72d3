#include "memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace rtbench {
namespace {

std::size_t status_kib(const std::string& field) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(field + ":", 0) == 0) {
            std::istringstream s(line.substr(field.size() + 1));
            std::size_t kib = 0;
            s >> kib;
            return kib * 1024;
        }
    }
    return 0;
}

template <class V>
std::size_t bytes(const V& v) {
    return v.capacity() * sizeof(typename V::value_type);
}

}  // namespace

std::size_t peak_rss_bytes() {
    return status_kib("VmHWM");
}

std::size_t current_rss_bytes() {
    return status_kib("VmRSS");
}

bool reset_peak_rss() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return bool(out);
}

std::size_t accel_bytes(const rt::Accel& a) {
    return sizeof a + bytes(a.spheres) + bytes(a.planes) + bytes(a.cylinders) + bytes(a.cones) +
           bytes(a.plane_scales) + bytes(a.bounded) + bytes(a.bounded_balls) + bytes(a.cylinder_boxes) +
           bytes(a.cone_boxes) + bytes(a.bvh.nodes) + bytes(a.bvh.items) + bytes(a.node_balls);
}

std::size_t prepared_scene_bytes(const rt::PreparedScene& s) {
    std::size_t n = accel_bytes(s.accel) - sizeof s.accel + sizeof s + bytes(s.sphere_looks) +
                    bytes(s.plane_looks) + bytes(s.cylinder_looks) + bytes(s.cone_looks) + bytes(s.lights) +
                    bytes(s.height_maps);
    for (const rt::HeightMap& m : s.height_maps) n += bytes(m.heights);
    return n;
}

}  // namespace rtbench
