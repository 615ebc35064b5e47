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

}  // namespace imphoton::test
