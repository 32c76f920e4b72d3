#include "lighting/shadow_test.h"

namespace rt {

bool is_in_shadow(const Accel& accel, const Vec3& origin, const Vec3& target) {
    const Vec3 to = target - origin;
    const double distance = glm::length(to);
    if (!(distance > 0.0)) return false;
    return any_hit(accel, Ray{origin, to / distance}, 0.0, distance);
}

}  // namespace rt
