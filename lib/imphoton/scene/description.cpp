#include "imphoton/scene/description.h"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "imphoton/core/error.h"
#include "imphoton/core/format.h"

namespace imphoton {

namespace {
std::string num(double d) {
    std::ostringstream o;
    o << d;
    return o.str();
}

}  // namespace

double physicalMemoryBytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0;
}

void checkImageFits(int width, int height, double memoryBytes) {
    const int64_t pixels = static_cast<int64_t>(width) * height;
    const double need = static_cast<double>(pixels) * kBytesPerPixel;
    const std::string image = "camera: an image of " + std::to_string(width) + " x " +
                              std::to_string(height) + " pixels (" + std::to_string(pixels) +
                              ") would need at least " + formatGigabytes(need) + " (" +
                              num(kBytesPerPixel) + " bytes per pixel)";
    if (pixels > (int64_t{1} << 28))
        throw InputError(image + ": more than the 268435456 pixels (2^28) imphoton renders");
    if (memoryBytes > 0 && need > 0.8 * memoryBytes)
        throw InputError(image + ", more than 80 % of this machine's " +
                         formatGigabytes(memoryBytes) + " of memory");
}

void checkCameraDesc(const CameraDesc& c) {
    const double maxFov = c.type == CameraType::Perspective ? 179.0 : 360.0;
    if (!(c.fovDeg > 0 && c.fovDeg <= maxFov))
        throw InputError("camera.fov_deg: must be in (0, " + num(maxFov) + "]");
    if (c.width <= 0) throw InputError("camera.width: must be a positive integer");
    if (c.height <= 0) throw InputError("camera.height: must be a positive integer");
    checkImageFits(c.width, c.height, physicalMemoryBytes());
    if (!isFinite(c.position) || !isFinite(c.lookAt) || !isFinite(c.up))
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
    if (l.type == LightDesc::Type::Luminaire) {
        if (!l.luminaire) throw InputError(where + ".file: no intensity distribution");
        const auto len = [](Vec3d v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); };
        const double a = len(l.aim), u = len(l.up);
        if (a == 0) throw InputError(where + ".aim: must not be zero");
        if (u == 0) throw InputError(where + ".up: must not be zero");
        const double c = (l.aim.x * l.up.x + l.aim.y * l.up.y + l.aim.z * l.up.z) / (a * u);
        if (std::fabs(c) > 0.9999) throw InputError(where + ".up: must not be parallel to aim");
        if (!(l.multiplier >= 0)) throw InputError(where + ".multiplier: must not be negative");
        if (!(l.color.luminance() > 0))
            throw InputError(where + ".color: must have a luminance above zero");
    }
}

}  // namespace imphoton
