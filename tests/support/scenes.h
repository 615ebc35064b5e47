#pragma once
// Small scenes built in C++ for the whole-render tests.
#include "imphoton/scene/description.h"

namespace imphoton::test {

inline ObjectDesc rectangle(Vec3d corner, Vec3d u, Vec3d v, uint32_t material,
                            const char* name = "rect") {
    ObjectDesc o;
    o.name = name;
    o.mesh = makeRectangle(corner, u, v);
    o.material = material;
    o.convex = true;
    return o;
}

inline ObjectDesc sphere(Vec3d c, double r, uint32_t material, const char* name = "sphere") {
    ObjectDesc o;
    o.name = name;
    o.kind = ObjectDesc::Kind::Sphere;
    o.center = c;
    o.radius = r;
    o.material = material;
    o.convex = true;
    return o;
}

inline CameraDesc lookDown(Vec3d eye, double fovDeg, int w, int h) {
    CameraDesc c;
    c.position = eye;
    c.lookAt = {eye.x, eye.y, eye.z - 1};
    c.up = {0, 1, 0};
    c.fovDeg = fovDeg;
    c.width = w;
    c.height = h;
    return c;
}

inline LightDesc uniformSky(float L) {
    LightDesc l;
    l.type = LightDesc::Type::UniformSky;
    l.luminance = Rgb(L);
    return l;
}

/// A sun of `lux` normal illuminance shining along -dir (dir points to the sun).
inline LightDesc sun(Vec3d dir, double lux) {
    LightDesc l;
    l.type = LightDesc::Type::Sun;
    l.direction = dir;
    l.illuminance = Rgb(static_cast<float>(lux));
    return l;
}

/// A lamp over a floor with a glass ball (caustics) and a glossy back wall, seen from the
/// front: an open box with every kind of path, for determinism and resume tests.
inline SceneDescription lampRoom(int width, int height) {
    SceneDescription d;
    d.camera.position = {0.5, -1.2, 0.5};
    d.camera.lookAt = {0.5, 0.5, 0.5};
    d.camera.width = width;
    d.camera.height = height;
    d.materials = {Material::diffuse(Rgb(0.7f, 0.6f, 0.5f)), Material::emitter(Rgb(50.f)),
                   Material::glossy(Rgb(0.9f), 0.3f), Material::dielectric(1.5f)};
    d.objects = {rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, "floor"),
                 rectangle({0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 2, "back"),
                 rectangle({0.3, 0.3, 0.99}, {0, 0.4, 0}, {0.4, 0, 0}, 1, "lamp"),
                 sphere({0.5, 0.5, 0.25}, 0.2, 3, "ball")};
    return d;
}

/// A zenith sun (100 klx) over a 2 km ground (rho 0.8) and a 4 m wall (rho 0.8) seen from
/// 3 m, 8 x 8 pixels: sun paths leave a 1.4 km disc, so cpim's imphotons in front of the wall
/// are starved of light.
inline SceneDescription sunlitWallOverGround() {
    SceneDescription d;
    d.materials = {Material::diffuse(Rgb(0.8f))};
    d.objects = {rectangle({-1000, -1000, 0}, {2000, 0, 0}, {0, 2000, 0}, 0, "ground"),
                 rectangle({-2, 0, 0}, {0, 0, 3}, {4, 0, 0}, 0, "wall")};
    d.lights = {sun({0, 0, 1}, 1e5)};
    d.camera.position = {0, -3, 1.5};
    d.camera.lookAt = {0, 0, 1.5};
    d.camera.up = {0, 0, 1};
    d.camera.fovDeg = 20;
    d.camera.width = d.camera.height = 8;
    return d;
}

/// The same wall and ground seen from the ground's side: the camera looks at the sunlit ground
/// before the wall, so the imphotons (the second camera vertex) lie on the wall, which the
/// sun's light reaches after one bounce off the ground.
inline SceneDescription sunlitGroundBeforeWall() {
    SceneDescription d = sunlitWallOverGround();
    d.camera.lookAt = {0, -0.5, 0};
    return d;
}

}  // namespace imphoton::test
