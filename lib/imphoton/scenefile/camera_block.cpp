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
    n.finish();
    return c;
}

}  // namespace imphoton::scenefile::detail
