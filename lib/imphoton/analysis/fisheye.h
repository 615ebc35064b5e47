#pragma once
// The geometry of a fisheye luminance image: the same mapping as the renderer's fisheye
// camera (scene/camera.h): an image circle of diameter min(width, height) pixels centred on
// the image, equidistant (r proportional to theta) or equisolid (r proportional to
// 2 sin(theta/2)), view direction +z, image up +y, image right +x.
#include "imphoton/core/vec.h"

namespace imphoton::analysis {

enum class Projection { Equidistant, Equisolid };

class FisheyeGeometry {
  public:
    FisheyeGeometry(Projection p, double fovDeg, int width, int height);

    /// False outside the image circle.
    bool inside(int x, int y) const;
    /// Unit direction of the pixel centre in the camera frame.
    Vec3d direction(int x, int y) const;
    /// Angle from the view direction (rad).
    double theta(int x, int y) const;
    /// Solid angle of the pixel (sr): the Jacobian of the projection at its centre
    /// (equidistant: (dtheta/dr)² sin(theta)/theta; equisolid: constant, the map is equal-area).
    double solidAngle(int x, int y) const;

    int width() const { return m_w; }
    int height() const { return m_h; }

  private:
    double radiusOf(int x, int y, double* cx, double* cy) const;  // normalised radius in [0, inf)
    Projection m_proj;
    double m_thetaMax, m_radiusPx;
    int m_w, m_h;
};

}  // namespace imphoton::analysis
