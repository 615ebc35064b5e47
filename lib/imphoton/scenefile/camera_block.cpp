// "camera": a perspective or fisheye camera (the builder checks the values).
#include "imphoton/scenefile/blocks.h"

namespace imphoton::scenefile::detail {

PolarizerKeys parsePolarizerKeys(Node& n, const Vec3d* defaultAxis) {
    PolarizerKeys k;
    k.axis = defaultAxis ? n.vec3("axis", *defaultAxis) : n.vec3("axis");
    if (!(length(k.axis) > 0)) n.failAt(n.keyPath("axis"), "must not be zero");
    k.axis = normalize(k.axis);
    k.transmittance = n.number("transmittance", 1.0);
    if (!(k.transmittance > 0 && k.transmittance <= 1))
        n.failAt(n.keyPath("transmittance"), "must be in (0, 1]");
    if (n.has("extinction_ratio")) {
        k.extinctionRatio = n.number("extinction_ratio");
        if (!(k.extinctionRatio >= 1)) n.failAt(n.keyPath("extinction_ratio"), "must be >= 1");
    }
    return k;
}

CameraDesc parseCamera(Node n) {
    CameraDesc c;
    const std::string type = n.string("type", "perspective");
    if (type == "perspective")
        c.type = CameraType::Perspective;
    else if (type == "fisheye")
        c.type = CameraType::Fisheye;
    else
        n.failAt(n.keyPath("type"),
                 "unknown camera type '" + type + "' (expected perspective or fisheye)");
    c.position = n.vec3("position");
    c.lookAt = n.vec3("look_at");
    c.up = n.vec3("up", {0, 0, 1});
    c.fovDeg = n.number("fov_deg", c.type == CameraType::Fisheye ? 180.0 : 40.0);
    c.width = n.integer("width", 320);
    c.height = n.integer("height", 240);
    if (c.type == CameraType::Fisheye) {
        const std::string proj = n.string("projection", "equidistant");
        if (proj == "equidistant")
            c.projection = FisheyeProjection::Equidistant;
        else if (proj == "equisolid")
            c.projection = FisheyeProjection::Equisolid;
        else
            n.failAt(n.keyPath("projection"),
                     "unknown projection '" + proj + "' (expected equidistant or equisolid)");
    }
    if (n.has("polarizer")) {
        // An analyzer in front of the lens (polarized sunglasses: axis straight up).
        Node p = n.child("polarizer");
        const PolarizerKeys k = parsePolarizerKeys(p);
        const Vec3d view = c.lookAt - c.position;
        if (length(view) > 0 && length(cross(k.axis, normalize(view))) < 1e-3)
            p.failAt(p.keyPath("axis"),
                     "lies along the line of sight: a polarizer's axis must lie across it");
        c.analyzerAxis = k.axis;
        c.analyzerTransmittance = k.transmittance;
        c.analyzerExtinction = k.extinctionRatio;
        p.finish();
    }
    n.finish();
    return c;
}

}  // namespace imphoton::scenefile::detail
