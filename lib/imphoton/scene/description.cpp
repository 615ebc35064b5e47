#include "imphoton/scene/description.h"

#include <cmath>
#include <sstream>

#include "imphoton/core/error.h"

namespace imphoton {

namespace {
bool finite(Vec3d v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
std::string num(double d) {
    std::ostringstream o;
    o << d;
    return o.str();
}
}  // namespace

void checkCameraDesc(const CameraDesc& c) {
    const double maxFov = c.type == CameraType::Perspective ? 179.0 : 360.0;
    if (!(c.fovDeg > 0 && c.fovDeg <= maxFov))
        throw InputError("camera.fov_deg: must be in (0, " + num(maxFov) + "]");
    if (c.width <= 0) throw InputError("camera.width: must be a positive integer");
    if (c.height <= 0) throw InputError("camera.height: must be a positive integer");
    if (static_cast<int64_t>(c.width) * c.height > (int64_t{1} << 28))
        throw InputError("camera: image of " + std::to_string(c.width) + " x " +
                         std::to_string(c.height) + " pixels is too large");
    if (!finite(c.position) || !finite(c.lookAt) || !finite(c.up))
        throw InputError("camera: position, look_at and up must be finite");
    const Vec3d fwd = c.lookAt - c.position;
    if (length(fwd) == 0) throw InputError("camera.look_at: must differ from position");
    if (length(c.up) == 0 || length(cross(normalize(fwd), normalize(c.up))) < 1e-6)
        throw InputError("camera.up: must not be zero or parallel to the view direction");
}

void checkLightDesc(const LightDesc& l, const std::string& where) {
    const bool directed = l.type == LightDesc::Type::Spot || l.type == LightDesc::Type::Sun;
    if (directed && length(l.direction) == 0)
        throw InputError(where + ".direction: must not be zero");
    if (l.type == LightDesc::Type::Spot &&
        !(l.innerDeg >= 0 && l.innerDeg <= l.outerDeg && l.outerDeg <= 180))
        throw InputError(where + ": need 0 <= inner_deg <= outer_deg <= 180");
    if (l.type == LightDesc::Type::Sun && !(l.angularDiameterDeg > 0 && l.angularDiameterDeg < 90))
        throw InputError(where + ".angular_diameter_deg: must be in (0, 90)");
}

}  // namespace imphoton
