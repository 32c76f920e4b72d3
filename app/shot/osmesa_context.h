// An offscreen GL 3.3 core context (OSMesa, llvmpipe) with its RGBA8 colour buffer.
#pragma once

#include <cstdint>
#include <vector>

namespace rt {

class OsmesaContext {
public:
    // Creates the context and makes it current. Throws std::runtime_error when OSMesa fails or
    // when gl* calls do not reach it (e.g. a libGL linked ahead of libOSMesa).
    OsmesaContext(int width, int height);
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

private:
    void* context_ = nullptr;  // OSMesaContext, kept opaque so osmesa.h stays in the .cpp
    std::vector<std::uint8_t> buffer_;
};

}  // namespace rt
