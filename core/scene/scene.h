// The scene model: plain data, one array per primitive kind, exactly what a .rt file can say.
// Colours are stored as parsed (integers 0..255); the renderer converts them to unit colours: 0..1, the value
// / 255.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rt {

using Vec3 = glm::dvec3;

struct Color8 {
    int r = 0, g = 0, b = 0;
    bool operator==(const Color8&) const = default;
};

// The two per-object options of the format: `checker:R,G,B` and `bump:PATH`.
struct ObjectOptions {
    std::optional<Color8> checker;  // second colour of the checkerboard
    std::string bump_path;          // as written in the file; empty = no bump map
    bool operator==(const ObjectOptions&) const = default;
};

struct Ambient {
    double ratio = 0.0;
    Color8 color;
    bool operator==(const Ambient&) const = default;
};

struct Camera {
    Vec3 position{0.0};
    Vec3 direction{0.0, 0.0, 1.0};  // unit length
    double fov_degrees = 70.0;      // horizontal, 0 < fov < 180
    bool operator==(const Camera&) const = default;
};

struct Light {
    Vec3 position{0.0};
    double brightness = 1.0;  // [0,1]
    Color8 color{255, 255, 255};
    bool operator==(const Light&) const = default;
};

struct Sphere {
    Vec3 center{0.0};
    double diameter = 1.0;
    Color8 color;
    ObjectOptions options;
    bool operator==(const Sphere&) const = default;
};

struct Plane {
    Vec3 point{0.0};
    Vec3 normal{0.0, 1.0, 0.0};  // unit length
    Color8 color;
    ObjectOptions options;
    bool operator==(const Plane&) const = default;
};

// A capped body around an axis, `center` the middle of its height: a cylinder (two caps of the
// diameter) or a cone (`axis` points toward the apex; the base cap, of the diameter, sits at
// center - axis * height / 2). The two have the same fields and are distinct types.
enum class BodyShape { cylinder, cone };
template <BodyShape>
struct CappedBody {
    Vec3 center{0.0};
    Vec3 axis{0.0, 1.0, 0.0};  // unit length
    double diameter = 1.0;
    double height = 1.0;
    Color8 color;
    ObjectOptions options;
    bool operator==(const CappedBody&) const = default;
};
using Cylinder = CappedBody<BodyShape::cylinder>;
using Cone = CappedBody<BodyShape::cone>;

// A scene holds at most this many objects of a kind (rt::PrimId numbers them in 30 bits).
constexpr std::size_t kMaxObjectsOfAKind = (std::size_t(1) << 30) - 1;

struct Scene {
    Ambient ambient;
    Camera camera;
    std::vector<Light> lights;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Cylinder> cylinders;
    std::vector<Cone> cones;
    bool operator==(const Scene&) const = default;

    std::size_t object_count() const {
        return spheres.size() + planes.size() + cylinders.size() + cones.size();
    }
};

}  // namespace rt
