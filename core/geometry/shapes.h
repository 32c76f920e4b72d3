// Shapes in the form intersection needs: derived quantities computed once per scene.
#pragma once

#include "scene/scene.h"

namespace rt {

struct SphereShape {
    Vec3 center{0.0};
    double radius = 0.5;
    double radius_sq = 0.25;
};

struct PlaneShape {
    Vec3 point{0.0};
    Vec3 normal{0.0, 1.0, 0.0};
};

struct CylinderShape {
    Vec3 center{0.0};  // middle of the height
    Vec3 axis{0.0, 1.0, 0.0};
    double radius = 0.5;
    double radius_sq = 0.25;
    double half_height = 0.5;
};

struct ConeShape {
    Vec3 center{0.0};          // middle of the height
    Vec3 axis{0.0, 1.0, 0.0};  // toward the apex
    Vec3 apex{0.0};
    double radius = 0.5;  // of the base cap
    double radius_sq = 0.25;
    double height = 1.0;
    double slope_sq = 0.25;  // (radius / height)^2
};

SphereShape make_shape(const Sphere& s);
PlaneShape make_shape(const Plane& p);
CylinderShape make_shape(const Cylinder& c);
ConeShape make_shape(const Cone& c);

}  // namespace rt
