#include "geometry/shapes.h"

namespace rt {

SphereShape make_shape(const Sphere& s) {
    const double r = s.diameter * 0.5;
    return {s.center, r, r * r};
}

PlaneShape make_shape(const Plane& p) {
    return {p.point, p.normal};
}

CylinderShape make_shape(const Cylinder& c) {
    const double r = c.diameter * 0.5;
    return {c.center, c.axis, r, r * r, c.height * 0.5};
}

ConeShape make_shape(const Cone& c) {
    const double r = c.diameter * 0.5;
    const double k = r / c.height;
    return {c.center, c.axis, c.center + c.axis * (c.height * 0.5), r, r * r, c.height, k * k};
}

}  // namespace rt
