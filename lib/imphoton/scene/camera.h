#pragma once
// Cameras measure luminance: a pixel's value is the mean radiance (cd/m²) arriving through
// it, with a box pixel filter; no exposure, no response curve.
//
// - perspective: pinhole, "fov_deg" is the vertical field of view.
// - fisheye: equidistant (r = f·theta) or equisolid (r = 2f·sin(theta/2)) projection of a
//   circle of diameter min(width, height) pixels centred on the image, "fov_deg" up to 360
//   (180 = hemispherical, as glare tools expect). Pixels outside the circle see nothing and
//   are flagged so the error estimate ignores them.
#include <cstdint>
#include <optional>
#include <vector>

#include "imphoton/core/frame.h"
#include "imphoton/geometry/ray.h"

namespace imphoton {

enum class CameraType { Perspective, Fisheye };
enum class FisheyeProjection { Equidistant, Equisolid };

class Camera {
  public:
    Camera() = default;
    /// position/lookAt/up in render coordinates; fovDeg as documented above.
    Camera(CameraType type, Vec3 position, Vec3 lookAt, Vec3 up, float fovDeg, int width,
           int height, FisheyeProjection projection = FisheyeProjection::Equidistant);

    /// Ray through image position (x, y) in pixels, (0,0) the top-left corner of the image.
    std::optional<Ray> generateRay(float x, float y) const;
    /// False for pixels of a fisheye outside its image circle.
    bool pixelHasView(int px, int py) const;
    /// pixelHasView for every pixel, row-major from the top (the film's view mask).
    std::vector<uint8_t> viewMask() const;

    int width() const { return m_width; }
    int height() const { return m_height; }
    CameraType type() const { return m_type; }
    FisheyeProjection projection() const { return m_projection; }
    float fovDeg() const { return m_fovDeg; }
    Vec3 position() const { return m_position; }
    /// n forward, s right, t up (the image's up).
    const Frame& frame() const { return m_frame; }
    /// Solid angle of one pixel at the image centre (sr), used for radius footprints.
    float pixelSolidAngle() const;

  private:
    CameraType m_type = CameraType::Perspective;
    FisheyeProjection m_projection = FisheyeProjection::Equidistant;
    Vec3 m_position;
    Frame m_frame;  // n = forward, s = right, t = up
    float m_fovDeg = 40;
    float m_tanHalf = 0;
    int m_width = 0, m_height = 0;
};

}  // namespace imphoton
