// "camera": a perspective or fisheye camera (the builder checks the values).
#include "imphoton/scenefile/blocks.h"

namespace imphoton::scenefile::detail {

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
        const Vec3d axis = p.vec3("axis");
        if (!(length(axis) > 0)) p.failAt(p.keyPath("axis"), "must not be zero");
        const Vec3d view = c.lookAt - c.position;
        if (length(view) > 0 && length(cross(normalize(axis), normalize(view))) < 1e-3)
            p.failAt(p.keyPath("axis"),
                     "lies along the line of sight: a polarizer's axis must lie across it");
        c.analyzerAxis = normalize(axis);
        c.analyzerTransmittance = p.number("transmittance", 1.0);
        if (!(c.analyzerTransmittance > 0 && c.analyzerTransmittance <= 1))
            p.failAt(p.keyPath("transmittance"), "must be in (0, 1]");
        if (p.has("extinction_ratio")) {
            c.analyzerExtinction = p.number("extinction_ratio");
            if (!(c.analyzerExtinction >= 1))
                p.failAt(p.keyPath("extinction_ratio"), "must be >= 1");
        }
        p.finish();
    }
    n.finish();
    return c;
}

}  // namespace imphoton::scenefile::detail
