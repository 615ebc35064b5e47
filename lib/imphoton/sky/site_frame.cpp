#include "imphoton/sky/site_frame.h"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include "imphoton/core/error.h"

namespace imphoton::sky {

struct SiteFrame::Impl {
    GeographicLib::LocalCartesian lc;
};

SiteFrame::SiteFrame(const Geodetic& o)
    : m_impl(std::make_unique<Impl>(
          Impl{GeographicLib::LocalCartesian(o.latitudeDeg, o.longitudeDeg, o.heightM)})) {}
SiteFrame::~SiteFrame() = default;

Vec3d SiteFrame::toEnu(const Geodetic& p) const {
    Vec3d e;
    m_impl->lc.Forward(p.latitudeDeg, p.longitudeDeg, p.heightM, e.x, e.y, e.z);
    return e;
}

Geodetic SiteFrame::toGeodetic(Vec3d enu) const {
    Geodetic g;
    m_impl->lc.Reverse(enu.x, enu.y, enu.z, g.latitudeDeg, g.longitudeDeg, g.heightM);
    return g;
}

double geodesicDistanceM(const Geodetic& a, const Geodetic& b) {
    double s12;
    GeographicLib::Geodesic::WGS84().Inverse(a.latitudeDeg, a.longitudeDeg, b.latitudeDeg,
                                             b.longitudeDeg, s12);
    return s12;
}

std::vector<double> routeHeadingsDeg(const std::vector<Geodetic>& w) {
    if (w.size() < 2) throw InputError("route: needs at least two waypoints");
    const auto& g = GeographicLib::Geodesic::WGS84();
    std::vector<double> out(w.size());
    double lastArrival = 0;
    for (size_t i = 0; i + 1 < w.size(); ++i) {
        double s12, azi1, azi2;
        g.Inverse(w[i].latitudeDeg, w[i].longitudeDeg, w[i + 1].latitudeDeg, w[i + 1].longitudeDeg,
                  s12, azi1, azi2);
        if (s12 < 1e-3)
            throw InputError("route: waypoints " + std::to_string(i) + " and " +
                             std::to_string(i + 1) + " coincide, the heading is undefined");
        out[i] = azi1 < 0 ? azi1 + 360 : azi1;
        lastArrival = azi2 < 0 ? azi2 + 360 : azi2;
    }
    out.back() = lastArrival;
    return out;
}

}  // namespace imphoton::sky
