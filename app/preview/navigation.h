// The preview's camera controller: orbit, pan, dolly and fly around a pivot, in pure maths (no
// window, no GL) so tests can drive it. Screen offsets are in pixels, y down, as GLFW gives them.
#pragma once

#include <optional>

#include "scene/scene.h"

namespace rt {

// How far ahead of the camera the pivot sits: the depth of the centre of the bounded objects
// along the view direction, or 10 units when there are none or that centre is behind the camera.
double pivot_distance(const Scene& scene);

class Navigator {
public:
    // `home` is the file's camera (unit direction, as the parser gives it); R returns to it exactly.
    Navigator(const Camera& home, double pivot_distance);

    const Camera& camera() const { return camera_; }
    Vec3 pivot() const { return camera_.position + camera_.direction * distance_; }
    double distance() const { return distance_; }

    // Turns the camera around the pivot, keeping its distance and looking at it. Dragging right
    // turns the scene right; pitch stops just short of straight up or down.
    void orbit(double dx, double dy);
    // As orbit, but about `center` (the selection's): yaw about the world's up through it, pitch
    // about the camera's right. Position and direction turn together, so `center` keeps its
    // place on screen (no jump when it is off the view's centre); the pivot stays as far ahead.
    void orbit_about(const Vec3& center, double dx, double dy);
    // Moves camera and pivot together so the point under the pivot follows the cursor;
    // `viewport_width` converts pixels to units at the pivot's depth.
    void pan(double dx, double dy, int viewport_width);
    // Wheel steps: positive moves toward the pivot, each step a fixed fraction of the distance,
    // so the camera never reaches or passes it.
    void dolly(double steps);
    // Moves camera and pivot along the view axes by (right, up, forward) units.
    void fly(double right, double up, double forward);
    // Back to the file's camera and pivot.
    void reset();
    // Jumps to `view` (a framed selection, a stored view), the pivot `distance` ahead; R still
    // returns to the file's camera.
    void look(const Camera& view, double distance);

    // Units per second for WASD/QE: half the distance to what the view's centre ray hits
    // (`ahead`), so each second covers half the way to it whether it is near or far, and never
    // under a fiftieth of the first pivot distance; half that distance when the ray hits nothing.
    // `fast` (Shift) four times that, `slow` (Alt) a quarter.
    double fly_speed(std::optional<double> ahead, bool fast, bool slow) const;

private:
    Camera home_;
    double home_distance_;
    Camera camera_;
    double distance_;
};

}  // namespace rt
