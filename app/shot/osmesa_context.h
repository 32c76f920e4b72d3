// An offscreen GL 3.3 core context from libOSMesa.so.8 (llvmpipe), with its RGBA8 colour buffer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "headless_context.h"

namespace rt {

// Loads libOSMesa.so.8 once; false, with dlerror's text in `error`, when it cannot be loaded.
bool load_osmesa(std::string& error);

class OsmesaContext final : public HeadlessContext {
public:
    // Creates the context and makes it current; load_osmesa() must have succeeded. Throws
    // std::runtime_error when OSMesa fails or when its GL entry points are incomplete.
    OsmesaContext(int width, int height);
    ~OsmesaContext() override;
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;
    const char* provider() const override { return "osmesa"; }

private:
    void* context_ = nullptr;  // OSMesaContext
    std::vector<std::uint8_t> buffer_;
};

}  // namespace rt
