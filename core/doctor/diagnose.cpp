// The scene doctor's checks. Each one proves its consequence from the renderer's own rules:
// primary rays accept hits at t > 0 (so a camera inside a closed object sees only its inside), a
// shadow ray starts off its surface by the shadow offset and is blocked by any surface it crosses
// before its sample on the light's disc, a light adds nothing where n.l <= 0, and two planes whose
// hits tie within kPlaneTie show the first one. The lengths come from renderer_tolerances.
#include "doctor/diagnose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

#include "geometry/bounds.h"
#include "lighting/shadow_calc.h"
#include "render/camera.h"

namespace rt {
namespace {

// Checks that compare every element of one list with every element of another are skipped when
// that takes more than this many tests (a fraction of a second); only generated scenes get there.
constexpr double kMaxPairs = double(1 << 24);

bool affordable(std::size_t a, std::size_t b) {
    return double(a) * double(b) <= kMaxPairs;
}

double max_abs(const Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// ---- The objects as the checks see them ------------------------------------------------------------

struct Ball {
    Vec3 center{0.0};
    double radius = 0.0;
};

enum class SolidShape { sphere, cylinder, cone };

// A closed object: a sphere, a capped cylinder or a capped cone.
struct Solid {
    SceneItem item;
    SolidShape shape = SolidShape::sphere;
    Vec3 center{0.0};
    Vec3 axis{0.0, 1.0, 0.0};  // toward a cone's apex
    double radius = 0.0;       // of the sphere, the cylinder or the cone's base
    double half_height = 0.0;
    Ball ball;  // around it
    Aabb box;   // around it (geometry/bounds.h)
};

struct FlatPlane {
    SceneItem item;
    Vec3 point{0.0};
    Vec3 normal{0.0, 1.0, 0.0};
    bool bumped = false;
    double distance(const Vec3& p) const { return glm::dot(p - point, normal); }  // signed
};

std::size_t solid_count(const Scene& scene) {
    return scene.spheres.size() + scene.cylinders.size() + scene.cones.size();
}

// The k-th solid: the spheres first, then the cylinders, then the cones.
Solid solid_at(const Scene& scene, std::size_t k) {
    if (k < scene.spheres.size()) {
        const Sphere& s = scene.spheres[k];
        const double r = s.diameter * 0.5;
        return {{ItemKind::sphere, k}, SolidShape::sphere,      s.center, {0, 1, 0}, r, 0.0,
                {s.center, r},         bounds_of(make_shape(s))};
    }
    auto body = [&](const auto& b, ItemKind kind, SolidShape shape, std::size_t i) -> Solid {
        const double r = b.diameter * 0.5, h = b.height * 0.5;
        return {
            {kind, i}, shape, b.center, b.axis, r, h, {b.center, std::hypot(r, h)}, bounds_of(make_shape(b))};
    };
    k -= scene.spheres.size();
    if (k < scene.cylinders.size())
        return body(scene.cylinders[k], ItemKind::cylinder, SolidShape::cylinder, k);
    k -= scene.cylinders.size();
    return body(scene.cones[k], ItemKind::cone, SolidShape::cone, k);
}

std::vector<FlatPlane> planes_of(const Scene& scene) {
    std::vector<FlatPlane> out;
    out.reserve(scene.planes.size());
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
        const Plane& p = scene.planes[i];
        out.push_back({{ItemKind::plane, i}, p.point, p.normal, !p.options.bump_path.empty()});
    }
    return out;
}

// Distance from (x, y) to the segment from a to b, in a plane.
double segment_distance(double x, double y, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double length2 = dx * dx + dy * dy;
    const double t = length2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / length2, 0.0, 1.0) : 0.0;
    return std::hypot(x - ax - t * dx, y - ay - t * dy);
}

// Exact signed distance to the solid's surface, negative inside. Cylinders and cones are solids of
// revolution: the nearest surface point lies in the point's half-plane through the axis, where the
// surface is two or three segments of the profile (rho from the axis, z along it).
double signed_distance(const Solid& s, const Vec3& p) {
    const Vec3 q = p - s.center;
    if (s.shape == SolidShape::sphere) return glm::length(q) - s.radius;
    const double z = glm::dot(q, s.axis);
    const double rho = glm::length(q - s.axis * z);
    const double r = s.radius, h = s.half_height;
    double d = 0.0;
    bool inside = false;
    if (s.shape == SolidShape::cylinder) {
        d = std::min({segment_distance(rho, z, 0, h, r, h), segment_distance(rho, z, r, -h, r, h),
                      segment_distance(rho, z, 0, -h, r, -h)});
        inside = rho < r && std::abs(z) < h;
    } else {  // the base cap at z = -h, the apex at z = h
        d = std::min(segment_distance(rho, z, 0, -h, r, -h), segment_distance(rho, z, r, -h, 0, h));
        inside = z > -h && z < h && rho < r * (h - z) / (2.0 * h);
    }
    return inside ? -d : d;
}

// ---- The renderer's lengths -------------------------------------------------------------------------

// The corner of the objects' box farthest from the camera: the shadow offset grows with the
// distance from the camera, so the tolerances there bound those of every object's points.
Vec3 farthest_corner(const Scene& scene) {
    const Aabb box = scene_bounds(scene);
    const Vec3& eye = scene.camera.position;
    if (box.empty()) return eye;
    Vec3 far;
    for (int k = 0; k < 3; ++k)
        far[k] = std::abs(box.lo[k] - eye[k]) > std::abs(box.hi[k] - eye[k]) ? box.lo[k] : box.hi[k];
    return far;
}

// renderer_tolerances for many points of one scene: the scene's terms computed once.
class ToleranceModel {
public:
    ToleranceModel(const Scene& scene, const DiagnoseSettings& settings)
        : bias_(settings.bias), camera_(scene.camera.position), coordinates_(coordinate_scale(scene)) {
        const ShadowConfig config = make_shadow_config(
            settings.sampler, settings.samples, int(scene.lights.size()), settings.radius, settings.bias);
        // The seed sampler's table can reach beyond the rim (shadow_sampling.h); every table is read
        // from its start, so its largest offset bounds every light's samples.
        reach_ = config.reach();
    }

    Tolerances at(const Vec3& p) const {
        const double coordinates = std::max(coordinates_, max_abs(p));
        const double unit = bias_unit_at(glm::length(p - camera_));  // as for a hit seen at p
        Tolerances t;
        t.rounding = calculate_shadow_bias(0.0, 1.0, unit, coordinates);
        t.surface = calculate_shadow_bias(bias_, 1.0, unit, coordinates);
        t.offset = calculate_shadow_bias(bias_, 0.0, unit, coordinates);
        t.reach = reach_;
        return t;
    }

private:
    double bias_;
    Vec3 camera_;
    double coordinates_, reach_ = 0.0;
};

// ---- The camera's view ------------------------------------------------------------------------------

// The pyramid of the primary rays through the pixel centres (render/camera.cpp): directions
// forward + right sx + up sy with |sx| <= (1 - 1/W) tan_x and |sy| <= (1 - 1/H) tan_y.
class View {
public:
    View(const Camera& camera, int width, int height)
        : cam_(make_camera_basis(camera, width, height)),
          sx_(std::max(0.0, 1.0 - 1.0 / cam_.width) * cam_.tan_x),
          sy_(std::max(0.0, 1.0 - 1.0 / cam_.height) * cam_.tan_y) {
        // Outward normals of the four sides; a point q (from the camera) is inside when q.n <= 0.
        sides_ = {glm::normalize(cam_.right - cam_.forward * sx_),
                  glm::normalize(-cam_.right - cam_.forward * sx_),
                  glm::normalize(cam_.up - cam_.forward * sy_), glm::normalize(-cam_.up - cam_.forward * sy_),
                  -cam_.forward};
    }

    const CameraBasis& basis() const { return cam_; }

    // No primary ray reaches into the ball: it lies wholly outside one side of the pyramid (or
    // behind the camera) by more than `margin`.
    bool misses(const Ball& ball, double margin) const {
        const Vec3 q = ball.center - cam_.position;
        const double slack = ball.radius + margin + 1e-9 * glm::length(q);  // rounding of the directions
        return std::any_of(sides_.begin(), sides_.end(),
                           [&](const Vec3& n) { return glm::dot(q, n) > slack; });
    }

    // The same for a box: all its corners lie outside one side.
    bool misses(const Aabb& box, double margin) const {
        for (const Vec3& n : sides_) {
            bool all_out = true;
            for (int corner = 0; corner < 8 && all_out; ++corner) {
                const Vec3 q = box_corner(box, corner) - cam_.position;
                all_out = glm::dot(q, n) > margin + 1e-9 * glm::length(q);
            }
            if (all_out) return true;
        }
        return false;
    }

    // No primary ray hits the plane: every pixel's direction runs parallel to it or away from it
    // (d.n is linear in sx and sy, so its extremes are at the pyramid's corners). `side` is the
    // camera's signed distance to the plane.
    bool misses(const FlatPlane& plane, double side) const {
        for (const double a : {-sx_, sx_}) {
            for (const double b : {-sy_, sy_}) {
                const Vec3 d = glm::normalize(cam_.forward + cam_.right * a + cam_.up * b);
                // Hit when t = -side / (d.n) > 0; 1e-12 is well above the rounding of d.
                if (std::copysign(1.0, side) * glm::dot(d, plane.normal) < 1e-12) return false;
            }
        }
        return true;
    }

    // The size in pixels of the screen rectangle that holds the projection of every point of the
    // box, which lies wholly in front of the camera; nullopt otherwise.
    std::optional<std::array<double, 2>> footprint(const std::array<Vec3, 8>& corners) const {
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        for (const Vec3& p : corners) {
            const Vec3 q = p - cam_.position;
            const double z = glm::dot(q, cam_.forward);
            if (!(z > 0.0)) return std::nullopt;
            const double s[2] = {glm::dot(q, cam_.right) / (z * cam_.tan_x),
                                 glm::dot(q, cam_.up) / (z * cam_.tan_y)};
            for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], s[k]), hi[k] = std::max(hi[k], s[k]);
        }
        // Pixel centres lie 2 / W apart in sx and 2 / H in sy.
        return std::array<double, 2>{(hi[0] - lo[0]) * 0.5 * cam_.width, (hi[1] - lo[1]) * 0.5 * cam_.height};
    }

    static Vec3 box_corner(const Aabb& box, int corner) {
        return {(corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                (corner & 4) ? box.hi.z : box.lo.z};
    }

private:
    CameraBasis cam_;
    double sx_, sy_;
    std::array<Vec3, 5> sides_;
};

// ---- Groups of findings ----------------------------------------------------------------------------

bool placed_before(const Finding& a, const Finding& b) {
    return a.place.line != b.place.line ? a.place.line < b.place.line : a.place.column < b.place.column;
}

// "N spheres" when they are all of a kind, else "N objects".
std::string subject(std::size_t count, const std::array<std::size_t, 8>& kinds) {
    const auto one = std::find(kinds.begin(), kinds.end(), count);
    const std::string what =
        one != kinds.end() ? std::string(kind_name(ItemKind(one - kinds.begin()))) + "s" : "objects";
    return with_thousands(count) + " " + what;
}

std::string summary_of(const std::string& name, std::size_t count, const std::array<std::size_t, 8>& kinds,
                       const DiagnoseSettings& settings) {
    const std::string n = with_thousands(count), who = subject(count, kinds);
    if (name == "camera-inside-object") return "the camera is inside " + n + " objects";
    if (name == "camera-on-surface") return "the camera lies on " + n + " surfaces";
    if (name == "light-inside-object") return who + " are inside closed objects";
    if (name == "light-on-surface") return who + " lie on surfaces";
    if (name == "light-behind-plane") return who + " are behind planes";
    if (name == "object-unlit") return who + " get no direct light";
    if (name == "object-hidden") return who + " are hidden inside closed objects";
    if (name == "planes-coincide") return who + " coincide with other planes";
    if (name == "object-below-pixel")
        return who + " are smaller than a pixel at " + std::to_string(settings.width) + "x" +
               std::to_string(settings.height);
    return n + " " + name + " warnings";
}

// ---- The checks -------------------------------------------------------------------------------------

class Doctor {
public:
    // Keeps every finding, or (per_kind > 0) the first per_kind of each name.
    Doctor(const ParsedScene& parsed, const DiagnoseSettings& settings, std::size_t per_kind = 0)
        : per_kind_(per_kind),
          parsed_(parsed),
          scene_(parsed.scene),
          tolerances_(scene_, settings),
          view_(scene_.camera, settings.width, settings.height),
          solid_count_(solid_count(scene_)),
          planes_(planes_of(scene_)),
          at_camera_(tolerances_.at(scene_.camera.position)),
          at_objects_(tolerances_.at(farthest_corner(scene_))),
          lights_(lights_of(scene_, tolerances_)) {
        // The checks of every solid against every other read them many times: kept when they are
        // few enough for those checks to run. A big scene makes each one again when it is read
        // (168 bytes a solid: a million of them would take more than the scene).
        if (affordable(solid_count_, solid_count_)) {
            solids_.reserve(solid_count_);
            for (std::size_t k = 0; k < solid_count_; ++k) solids_.push_back(solid_at(scene_, k));
        }
    }

    std::vector<Finding> run() {
        check_camera();
        check_lights();
        check_view();
        check_hidden_objects();
        check_unlit_objects();
        check_coincident_planes();
        check_tiny_objects();
        std::vector<Kept> all = std::move(findings_);
        for (auto& [name, kind] : kinds_) all.insert(all.end(), kind.first.begin(), kind.first.end());
        std::sort(all.begin(), all.end());
        std::vector<Finding> out;
        out.reserve(all.size());
        for (Kept& k : all) out.push_back(std::move(k.finding));
        return out;
    }

    std::vector<std::pair<std::string, std::size_t>> counts() const {
        std::vector<std::pair<std::string, std::size_t>> out;
        for (const auto& [name, kind] : kinds_) out.emplace_back(name, kind.count);
        return out;
    }

    // The findings kept (per_kind_ > 0) as groups by name, in the order of their first examples.
    std::vector<FindingGroup> groups(const DiagnoseSettings& settings) {
        std::vector<FindingGroup> out;
        for (auto& [name, kind] : kinds_) {
            std::sort_heap(kind.first.begin(), kind.first.end());
            FindingGroup g{name, {}, kind.count, {}};
            for (Kept& k : kind.first) g.examples.push_back(std::move(k.finding));
            if (g.count > g.examples.size()) g.summary = summary_of(name, g.count, kind.items, settings);
            out.push_back(std::move(g));
        }
        std::stable_sort(out.begin(), out.end(), [](const FindingGroup& a, const FindingGroup& b) {
            return placed_before(a.examples.front(), b.examples.front());
        });
        return out;
    }

private:
    // ---- The camera ----

    void check_camera() {
        const Vec3& eye = scene_.camera.position;
        const bool lights = affordable(lights_.size(), solid_count_);  // for each solid around it
        for (std::size_t k = 0; k < solid_count_; ++k) {
            const Solid s = solid(k);
            const double d = signed_distance(s, eye);
            if (std::abs(d) <= at_camera_.rounding) {
                camera_on_closed_surface_ = true;
                add("camera-on-surface", camera(),
                    "camera lies on the surface of " + the(s.item) + "; what it sees of that surface " +
                        "depends on rounding");
            } else if (d < 0.0) {
                camera_inside_ = true;
                const bool dark = lights && std::all_of(lights_.begin(), lights_.end(),
                                                        [&](const LightAt& l) { return l.outside(s); });
                add("camera-inside-object", camera(),
                    "camera is inside " + the(s.item) + "; only the " + kind_name(s.item.kind) +
                        "'s inside and what it encloses can be seen" +
                        (dark ? ", and every light is outside it" : ""));
            }
        }
        for (const FlatPlane& p : planes_) {
            if (std::abs(p.distance(eye)) <= at_camera_.rounding)
                add("camera-on-surface", camera(),
                    "camera lies in " + the(p.item) + "; the plane is seen edge on, so it is missing from " +
                        "the image or drawn wrongly");
        }
    }

    // ---- The lights ----

    // A light with its tolerances, and its relations to the objects.
    struct LightAt {
        std::size_t index = 0;
        Vec3 position{0.0};
        Tolerances tol;
        std::vector<Solid> inside;               // solids it is deep inside (its whole disc)
        std::vector<const FlatPlane*> shut_out;  // planes it is behind, as the camera sees them
        // Its whole disc lies outside the solid, beyond the shortest shadow offset.
        bool outside(const Solid& s) const { return signed_distance(s, position) > tol.surface + tol.reach; }
        bool deep_inside(const Solid& s) const {
            return signed_distance(s, position) < -(tol.surface + tol.reach);
        }
    };

    static std::vector<LightAt> lights_of(const Scene& scene, const ToleranceModel& tolerances) {
        std::vector<LightAt> out;
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Vec3& p = scene.lights[i].position;
            out.push_back({i, p, tolerances.at(p), {}, {}});
        }
        return out;
    }

    void check_lights() {
        const bool solids = affordable(lights_.size(), solid_count_);
        const bool planes = affordable(lights_.size(), planes_.size());
        for (LightAt& light : lights_) {
            const SceneItem item{ItemKind::light, light.index};
            for (std::size_t k = 0; solids && k < solid_count_; ++k) {
                const Solid s = solid(k);
                const double d = signed_distance(s, light.position);
                if (std::abs(d) <= light.tol.surface) {
                    add("light-on-surface", item,
                        "light lies on the surface of " + the(s.item) + "; it reaches the " +
                            kind_name(s.item.kind) + "'s outside only at grazing angles");
                } else if (light.deep_inside(s)) {
                    light.inside.push_back(s);
                    add("light-inside-object", item,
                        "light is inside " + the(s.item) + "; it lights only the " + kind_name(s.item.kind) +
                            "'s inside and what lies within it");
                }
            }
            if (!planes) continue;
            for (const FlatPlane& p : planes_) {
                const double d = p.distance(light.position);
                if (std::abs(d) <= light.tol.surface) {
                    add("light-on-surface", item,
                        "light lies in " + the(p.item) + "; it reaches the plane only at grazing angles");
                } else if (behind(p, light, light.tol.surface + light.tol.reach)) {
                    if (light.shut_out.empty())
                        add("light-behind-plane", item,
                            "light is on the far side of " + the(p.item) + " from the camera; none of its " +
                                "light reaches the camera's side of that plane");
                    light.shut_out.push_back(&p);
                }
            }
        }
    }

    // The light lies on the side of the plane away from the camera, farther than `margin` from it
    // (and the camera is off the plane).
    bool behind(const FlatPlane& p, const LightAt& light, double margin) const {
        const double eye = p.distance(scene_.camera.position);
        if (std::abs(eye) <= at_camera_.rounding) return false;
        return std::copysign(1.0, eye) * p.distance(light.position) < -margin;
    }

    // ---- What the camera sees ----

    bool out_of_view(const Solid& s) const {
        return view_.misses(s.ball, at_objects_.rounding) || view_.misses(s.box, at_objects_.rounding);
    }

    void check_view() {
        if (scene_.object_count() == 0 || camera_inside_ || camera_on_closed_surface_) return;
        for (std::size_t k = 0; k < solid_count_; ++k) {
            if (!out_of_view(solid(k))) return;
        }
        bool edge_on = false;
        for (const FlatPlane& p : planes_) {
            const double side = p.distance(scene_.camera.position);
            edge_on = edge_on || std::abs(side) <= at_camera_.rounding;
            if (std::abs(side) > at_camera_.rounding && !view_.misses(p, side)) return;
        }
        char fov[32];
        std::snprintf(fov, sizeof fov, "%g", scene_.camera.fov_degrees);
        add("nothing-in-view", camera(),
            std::string("no object is in view: each lies behind the camera, outside its ") + fov +
                " degree field of view" + (edge_on ? " or edge on" : "") +
                "; the image is all background (black)");
    }

    // ---- Objects no light reaches ----

    // Why `light` cannot reach the points of `x` (a solid or a plane) that the camera sees, for a
    // reason of `x`'s own (1: x is a plane the light is behind) or of the light's (2: the light is
    // shut in a solid that x lies outside of, or behind a plane that x lies in front of); 0 if none.
    int blocked(const LightAt& light, const Solid* x, const FlatPlane* px) const {
        const Tolerances& t = at_objects_;
        // A plane's shadow rays start on the camera's side: behind it is certainly dark (without a
        // bump map n.l < 0 already; with one, every sample lies behind it).
        if (px && behind(*px, light, px->bumped ? light.tol.surface + light.tol.reach : light.tol.surface))
            return 1;
        const double clear = t.offset + t.rounding;  // shadow-ray origins stay on the same side
        for (const Solid& z : light.inside) {
            if (x && z.item == x->item) continue;
            if (x ? signed_distance(z, x->ball.center) > x->ball.radius + clear
                  : std::abs(px->distance(z.ball.center)) > z.ball.radius + clear)
                return 2;
        }
        if (!x) return 0;
        for (const FlatPlane* p : light.shut_out) {
            const double eye = p->distance(scene_.camera.position);
            if (std::copysign(1.0, eye) * p->distance(x->ball.center) > x->ball.radius + clear) return 2;
        }
        return 0;
    }

    // The first solid other than x that holds x's ball more than `clear` inside and satisfies `test`.
    template <class Test>
    std::optional<Solid> enclosure(const Solid& x, double clear, Test&& test) const {
        for (std::size_t k = 0; k < solid_count_; ++k) {
            const Solid y = solid(k);
            if (!(y.item == x.item) && signed_distance(y, x.ball.center) < -(x.ball.radius + clear) &&
                test(y))
                return y;
        }
        return std::nullopt;
    }

    // A solid inside a closed one that the camera is outside of: every primary ray toward it
    // crosses the enclosing surface first.
    void check_hidden_objects() {
        if (!affordable(solid_count_, solid_count_)) return;
        const Vec3& eye = scene_.camera.position;
        hidden_.assign(solid_count_, false);
        for (std::size_t i = 0; i < solid_count_; ++i) {
            const auto around = enclosure(solid(i), at_objects_.rounding, [&](const Solid& y) {
                return signed_distance(y, eye) > at_camera_.rounding;
            });
            if (!around) continue;
            hidden_[i] = true;
            add("object-hidden", solid(i).item,
                std::string(kind_name(solid(i).item.kind)) + " is inside " + the(around->item) +
                    "; the camera is outside it, so it cannot be seen");
        }
    }

    bool hidden(const Solid& s) const { return !hidden_.empty() && hidden_[index_of(s.item)]; }

    void check_unlit_objects() {
        std::size_t per_object = 0;  // the tests blocked() makes for one object
        for (const LightAt& l : lights_) per_object += 1 + l.inside.size() + l.shut_out.size();
        if (!affordable(solid_count_ + planes_.size(), per_object)) return;
        const bool enclosures = affordable(solid_count_, solid_count_);
        const double clear = at_objects_.offset + at_objects_.rounding;  // for shadow-ray origins
        auto check = [&](const Solid* x, const FlatPlane* px) {
            if (x ? hidden(*x) || out_of_view(*x)
                  : edge_on(*px) || view_.misses(*px, px->distance(scene_.camera.position)))
                return;
            std::size_t own = 0;               // lights x itself shuts out
            std::vector<const LightAt*> open;  // lights with no reason yet
            for (const LightAt& light : lights_) {
                const int why = blocked(light, x, px);
                own += why == 1;
                if (why == 0) open.push_back(&light);
            }
            const std::optional<Solid> around =
                x && !open.empty() && enclosures
                    ? enclosure(*x, clear,
                                [&](const Solid& y) {
                                    return std::all_of(open.begin(), open.end(),
                                                       [&](const LightAt* l) { return l->outside(y); });
                                })
                    : std::nullopt;
            // A light shut in a solid or behind a plane is warned about on its own line; an object is
            // named only when it is dark for a reason of its own.
            if (!around && (!open.empty() || own == 0)) return;
            const SceneItem item = x ? x->item : px->item;
            const std::string why = around && open.size() == lights_.size()
                                        ? "it is inside " + the(around->item) + ", every light outside"
                                    : own == lights_.size()
                                        ? "every light is on its far side from the camera"
                                        : "each light is behind it, outside what holds it or shut off";
            add("object-unlit", item,
                std::string(kind_name(item.kind)) + " gets no direct light (" + why +
                    "); it shows in ambient light only");
        };
        for (std::size_t k = 0; k < solid_count_; ++k) {
            const Solid s = solid(k);
            check(&s, nullptr);
        }
        for (const FlatPlane& p : planes_) check(nullptr, &p);
    }

    bool edge_on(const FlatPlane& p) const {
        return std::abs(p.distance(scene_.camera.position)) <= at_camera_.rounding;
    }

    // ---- Coincident planes ----

    // The same plane written twice (through other points, or with the normal flipped): parallel
    // to rounding, and so close that every primary ray's hits tie (Hit::closer, kPlaneTie) or
    // that rounding cannot tell them apart.
    void check_coincident_planes() {
        if (!affordable(planes_.size(), planes_.size())) return;
        const Vec3& eye = scene_.camera.position;
        for (std::size_t j = 1; j < planes_.size(); ++j) {
            for (std::size_t i = 0; i < j; ++i) {
                const FlatPlane &a = planes_[i], &b = planes_[j];
                if (glm::length(glm::cross(a.normal, b.normal)) >
                    16.0 * std::numeric_limits<double>::epsilon())
                    continue;
                const double apart = std::abs(a.distance(b.point));
                // Half the tie: the ratio of the two hit distances stays inside it with room for rounding.
                if (apart > std::max(at_objects_.rounding, 0.5 * kPlaneTie * std::abs(a.distance(eye))))
                    continue;
                add("planes-coincide", b.item,
                    "plane coincides with " + the(a.item) + "; the renderer draws that plane in its place");
                break;
            }
        }
    }

    // ---- Objects smaller than a pixel ----

    void check_tiny_objects() {
        const CameraBasis& cam = view_.basis();
        for (std::size_t k = 0; k < solid_count_; ++k) {
            const Solid s = solid(k);
            if (hidden(s) || out_of_view(s)) continue;
            std::array<Vec3, 8> ball_box, box;
            for (int k = 0; k < 8; ++k) {
                const double r = s.ball.radius;
                ball_box[k] = s.ball.center + cam.right * ((k & 1) ? r : -r) + cam.up * ((k & 2) ? r : -r) +
                              cam.forward * ((k & 4) ? r : -r);
                box[k] = View::box_corner(s.box, k);
            }
            const auto a = view_.footprint(ball_box), b = view_.footprint(box);
            if (!a && !b) continue;
            const double w = std::min(a ? (*a)[0] : 1e300, b ? (*b)[0] : 1e300);
            const double h = std::min(a ? (*a)[1] : 1e300, b ? (*b)[1] : 1e300);
            if (!(w < 1.0 && h < 1.0)) continue;
            char size[96];
            std::snprintf(size, sizeof size, " at %dx%d (%.2g x %.2g pixels)", cam.width, cam.height, w, h);
            add("object-below-pixel", s.item,
                std::string(kind_name(s.item.kind)) + " is smaller than a pixel" + size +
                    "; it covers at most one pixel");
        }
    }

    // ---- Helpers ----

    Solid solid(std::size_t k) const { return solids_.empty() ? solid_at(scene_, k) : solids_[k]; }

    // The solid's number in solid_at's order.
    std::size_t index_of(const SceneItem& item) const {
        if (item.kind == ItemKind::sphere) return item.index;
        if (item.kind == ItemKind::cylinder) return scene_.spheres.size() + item.index;
        return scene_.spheres.size() + scene_.cylinders.size() + item.index;
    }

    SceneItem camera() const { return {ItemKind::camera, 0}; }

    SourcePlace place_of(SceneItem item) const { return rt::place_of(parsed_.places, item); }

    // "the sphere on line 7"
    std::string the(SceneItem item) const {
        return std::string("the ") + kind_name(item.kind) + " on line " + std::to_string(place_of(item).line);
    }

    // A finding and its rank in the list: by place, then in the order the checks found them.
    struct Kept {
        int line = 0, column = 0;
        std::size_t order = 0;
        Finding finding;
        bool operator<(const Kept& o) const {
            return line != o.line ? line < o.line : column != o.column ? column < o.column : order < o.order;
        }
    };
    struct Kind {
        std::size_t count = 0;
        std::array<std::size_t, 8> items{};  // how many findings are about each ItemKind
        std::vector<Kept> first;             // a max-heap of the per_kind_ first
    };

    void add(const char* name, SceneItem item, std::string message) {
        const SourcePlace place = place_of(item);
        Kept kept{place.line, place.column, order_++, {name, item, place, std::move(message)}};
        if (per_kind_ == 0) return findings_.push_back(std::move(kept));
        Kind& kind = kinds_[name];
        ++kind.count;
        ++kind.items[std::size_t(item.kind)];
        if (kind.first.size() == per_kind_ && !(kept < kind.first.front())) return;
        kind.first.push_back(std::move(kept));
        std::push_heap(kind.first.begin(), kind.first.end());
        if (kind.first.size() > per_kind_) {
            std::pop_heap(kind.first.begin(), kind.first.end());
            kind.first.pop_back();
        }
    }

    std::size_t per_kind_;
    const ParsedScene& parsed_;
    const Scene& scene_;
    ToleranceModel tolerances_;
    View view_;
    std::size_t solid_count_;
    std::vector<Solid> solids_;  // solid_at of each, when few (see the constructor)
    std::vector<FlatPlane> planes_;
    Tolerances at_camera_, at_objects_;
    std::vector<LightAt> lights_;
    std::vector<bool> hidden_;  // by solid, once check_hidden_objects ran
    bool camera_inside_ = false, camera_on_closed_surface_ = false;
    std::vector<Kept> findings_;         // every finding (per_kind_ 0)
    std::map<std::string, Kind> kinds_;  // else the first of each name
    std::size_t order_ = 0;
};

}  // namespace

Tolerances renderer_tolerances(const Scene& scene, const DiagnoseSettings& settings, const Vec3& at) {
    return ToleranceModel(scene, settings).at(at);
}

std::vector<Finding> diagnose_scene(const ParsedScene& parsed, const DiagnoseSettings& settings) {
    return Doctor(parsed, settings).run();
}

DiagnoseSummary diagnose_scene(const ParsedScene& parsed, const DiagnoseSettings& settings,
                               std::size_t per_kind) {
    Doctor doctor(parsed, settings, std::max<std::size_t>(per_kind, 1));
    DiagnoseSummary summary;
    summary.findings = doctor.run();
    summary.counts = doctor.counts();
    return summary;
}

std::vector<FindingGroup> diagnose_grouped(const ParsedScene& parsed, const DiagnoseSettings& settings) {
    Doctor doctor(parsed, settings, kExamplesPerGroup);
    doctor.run();
    return doctor.groups(settings);
}

std::size_t warned_items(const std::vector<FindingGroup>& groups) {
    std::size_t n = 0;
    for (const FindingGroup& g : groups) n += g.count;
    return n;
}

std::string format_summary(const std::string& file, const FindingGroup& group) {
    return file + ": warning: " + group.summary;
}

std::string with_thousands(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string format_finding(const std::string& file, const Finding& finding) {
    return file + ":" + std::to_string(finding.place.line) + ":" + std::to_string(finding.place.column) +
           ": warning: " + finding.message;
}

}  // namespace rt
