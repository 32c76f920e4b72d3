// The .rt writer: one element per line in a fixed order, numbers in the shortest fixed-point form
// that reads back to the same double, so parse_scene(write_scene(s)) == s.
#include "scene/writer.h"

#include <array>
#include <charconv>

#include "scene/scene_item.h"

namespace rt {

namespace {

// Shortest round-trip digits without an exponent (the format has none): 1e-5 -> "0.00001".
void put_number(std::string& out, double value) {
    std::array<char, 512> buffer;  // the longest fixed form of a double is about 330 characters
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
    out.append(buffer.data(), result.ptr);
}

void put_int(std::string& out, int value) {
    std::array<char, 16> buffer;
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
}

void put_vector(std::string& out, const Vec3& v) {
    out += ' ';
    put_number(out, v.x);
    out += ',';
    put_number(out, v.y);
    out += ',';
    put_number(out, v.z);
}

void put_scalar(std::string& out, double value) {
    out += ' ';
    put_number(out, value);
}

void put_colour(std::string& out, const Color8& c) {
    put_int(out, c.r);
    out += ',';
    put_int(out, c.g);
    out += ',';
    put_int(out, c.b);
}

// The colour, then the options, then the line end: the tail shared by every object.
void put_surface(std::string& out, const Color8& colour, const ObjectOptions& options) {
    out += ' ';
    put_colour(out, colour);
    if (options.checker) {
        out += " checker:";
        put_colour(out, *options.checker);
    }
    if (!options.bump_path.empty()) out += " bump:" + options.bump_path;
    out += '\n';
}

template <class Body>
void put_body(std::string& out, std::string_view id, const Body& body) {
    out += id;
    put_vector(out, body.center);
    put_vector(out, body.axis);
    put_scalar(out, body.diameter);
    put_scalar(out, body.height);
    put_surface(out, body.color, body.options);
}

}  // namespace

void write_element(std::string& out, const Ambient& ambient) {
    out += element_kind(ItemKind::ambient).text;
    put_scalar(out, ambient.ratio);
    out += ' ';
    put_colour(out, ambient.color);
    out += '\n';
}

void write_element(std::string& out, const Camera& camera) {
    out += element_kind(ItemKind::camera).text;
    put_vector(out, camera.position);
    put_vector(out, camera.direction);
    put_scalar(out, camera.fov_degrees);
    out += '\n';
}

void write_element(std::string& out, const Light& light) {
    out += element_kind(ItemKind::light).text;
    put_vector(out, light.position);
    put_scalar(out, light.brightness);
    out += ' ';
    put_colour(out, light.color);
    out += '\n';
}

void write_element(std::string& out, const Sphere& sp) {
    out += element_kind(ItemKind::sphere).text;
    put_vector(out, sp.center);
    put_scalar(out, sp.diameter);
    put_surface(out, sp.color, sp.options);
}

void write_element(std::string& out, const Plane& pl) {
    out += element_kind(ItemKind::plane).text;
    put_vector(out, pl.point);
    put_vector(out, pl.normal);
    put_surface(out, pl.color, pl.options);
}

void write_element(std::string& out, const Cylinder& cy) {
    put_body(out, element_kind(ItemKind::cylinder).text, cy);
}

void write_element(std::string& out, const Cone& co) {
    put_body(out, element_kind(ItemKind::cone).text, co);
}

std::string write_scene(const Scene& scene) {
    std::string out;
    write_element(out, scene.ambient);
    write_element(out, scene.camera);
    for (const Light& light : scene.lights) write_element(out, light);
    for (const Sphere& sp : scene.spheres) write_element(out, sp);
    for (const Plane& pl : scene.planes) write_element(out, pl);
    for (const Cylinder& cy : scene.cylinders) write_element(out, cy);
    for (const Cone& co : scene.cones) write_element(out, co);
    return out;
}

}  // namespace rt
