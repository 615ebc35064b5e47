#pragma once
// Materials: parameters with typed constructors; at a hit, bsdfAt() returns a BSDF value
// (a closed set, dispatched statically through std::variant) with textures resolved.
// The emissive part of an emitter material is described by emission(); the area light that
// samples it lives in lights/area.h.
#include <memory>
#include <string>
#include <utility>
#include <variant>

#include "imphoton/core/frame.h"
#include "imphoton/core/image.h"
#include "imphoton/materials/coated.h"
#include "imphoton/materials/dielectric.h"
#include "imphoton/materials/diffuse.h"
#include "imphoton/materials/glossy.h"
#include "imphoton/materials/mirror.h"

namespace imphoton {

using Bsdf =
    std::variant<DiffuseBsdf, MirrorBsdf, DielectricBsdf, CoatedBsdf, GgxBsdf, AbsorberBsdf>;

enum class MaterialType {
    Diffuse,
    Mirror,
    Dielectric,
    Coated,
    Glossy,
    Emitter,
    Absorber,
    Polarizer
};

struct Material {
    std::string name;
    MaterialType type = MaterialType::Diffuse;
    Rgb reflectance{0.f};
    Rgb transmittance{0.f};
    float ior = 1.5f;
    float roughness = 0.2f;
    // Emitter only: Lambertian luminance in cd/m²; with a texture t (linear, 0..1) the
    // luminance is L * (black_level + (1 - black_level) * t): an LCD whose black pixels
    // still pass a fraction of the backlight.
    Rgb luminance{0.f};
    std::shared_ptr<const ImageRgb> texture;
    float blackLevel = 0.f;
    // Emitter only: linearly polarized light, its E field along polarizationAxis projected
    // perpendicular to each emitted ray (zero: unpolarized), with degree polarizationDegree
    // (an LCD's polarizer: 1). The luminance above is the total (Stokes S0).
    // A polarizer sheet's transmission axis, projected across each ray, too.
    Vec3 polarizationAxis{0.f, 0.f, 0.f};
    float polarizationDegree = 1.f;
    // Polarizer only: the ratio of the principal transmittances k1 / k2 (k1 = transmittance).
    double extinctionRatio = INFINITY;
    // Coated only, optional: power reflectances and transmittances for s and p light (the
    // unpolarized pair above is their mean); negative when not given.
    double reflectanceS = -1, reflectanceP = -1, transmittanceS = -1, transmittanceP = -1;
    bool twoSided = false;

    static Material diffuse(Rgb rho) { return make(MaterialType::Diffuse, rho); }
    static Material mirror(Rgb r) { return make(MaterialType::Mirror, r); }
    static Material dielectric(float ior);
    static Material coated(Rgb r, Rgb t);
    static Material glossy(Rgb f0, float roughness);
    static Material emitter(Rgb luminance, Rgb reflectance = Rgb(0.f));
    static Material absorber() { return make(MaterialType::Absorber, Rgb()); }
    /// A sheet polarizer: straight-through transmission k1 for E along the axis (projected
    /// across the ray), k1 / extinctionRatio across it; no reflection.
    static Material polarizer(Vec3 axis, float k1, double extinctionRatio = INFINITY);
    /// A coating with s and p reflectances and transmittances.
    static Material coatedSP(double Rs, double Rp, double Ts, double Tp);

    /// Glass or a transmitting coating: a delta surface that lets light through unbent
    /// when it is a pane (integrators/window_chain.h).
    bool isWindow() const {
        return type == MaterialType::Dielectric || type == MaterialType::Polarizer ||
               (type == MaterialType::Coated && !transmittance.isBlack());
    }
    /// A coating with separate s and p figures.
    bool hasSP() const { return type == MaterialType::Coated && reflectanceS >= 0; }
    /// Changes the polarization of light it passes (beyond what a dielectric's or a mirror's
    /// geometry does): a polarizer sheet or a coating with unequal s and p figures.
    bool polarizes() const {
        return type == MaterialType::Polarizer ||
               (hasSP() && (reflectanceS != reflectanceP || transmittanceS != transmittanceP));
    }
    bool isEmissive() const { return type == MaterialType::Emitter && !luminance.isBlack(); }
    bool isPolarizedEmitter() const {
        return type == MaterialType::Emitter && dot(polarizationAxis, polarizationAxis) > 0.f &&
               polarizationDegree > 0.f;
    }
    /// Scatters only into discrete directions (mirror, glass, coating): its BSDF is delta.
    bool isDelta() const;
    /// Scatters into a continuum of directions (diffuse, glossy, a reflecting emitter).
    bool scattersDiffusely() const;
    /// A glossy lobe so narrow (roughness below kNearSpecularRoughness) that a density
    /// estimate on it is noisy: the BSDF is a spike.
    bool isNearSpecular() const {
        return type == MaterialType::Glossy && roughness < kNearSpecularRoughness;
    }
    static constexpr float kNearSpecularRoughness = 0.1f;
    /// Emitted luminance at texture coordinate uv toward a direction with cosine cosOut
    /// against the surface normal (negative: the back side).
    Rgb emission(Vec2 uv, float cosOut) const;
    /// Mean emitted luminance over the texture (for light power).
    Rgb meanEmission() const;
    Bsdf bsdfAt(Vec2 uv) const;

  private:
    static Material make(MaterialType t, Rgb r) {
        Material m;
        m.type = t;
        m.reflectance = r;
        return m;
    }
};

/// True for BSDFs that scatter only into discrete directions (mirror, glass, coating).
inline bool isDeltaBsdf(const Bsdf& b) {
    return std::visit([](const auto& m) { return m.isDelta(); }, b);
}
inline bool isAbsorber(const Bsdf& b) {
    return std::holds_alternative<AbsorberBsdf>(b);
}

/// A BSDF placed on a surface: world <-> local conversion around the shading frame.
struct SurfaceBsdf {
    Bsdf bsdf;
    Frame frame;

    Rgb f(Vec3 woW, Vec3 wiW, TransportMode mode) const {
        const Vec3 wo = frame.toLocal(woW), wi = frame.toLocal(wiW);
        return std::visit([&](const auto& m) { return m.f(wo, wi, mode); }, bsdf);
    }
    float pdf(Vec3 woW, Vec3 wiW, TransportMode mode) const {
        const Vec3 wo = frame.toLocal(woW), wi = frame.toLocal(wiW);
        return std::visit([&](const auto& m) { return m.pdf(wo, wi, mode); }, bsdf);
    }
    /// f and pdf of one direction pair in one dispatch (what next-event estimation needs).
    std::pair<Rgb, float> evaluate(Vec3 woW, Vec3 wiW, TransportMode mode) const {
        const Vec3 wo = frame.toLocal(woW), wi = frame.toLocal(wiW);
        return std::visit(
            [&](const auto& m) {
                return std::pair{m.f(wo, wi, mode), m.pdf(wo, wi, mode)};
            },
            bsdf);
    }
    std::optional<BsdfSample> sample(Vec3 woW, float uc, Vec2 u, TransportMode mode) const {
        const Vec3 wo = frame.toLocal(woW);
        auto s = std::visit([&](const auto& m) { return m.sample(wo, uc, u, mode); }, bsdf);
        if (s) s->wi = frame.toWorld(s->wi);
        return s;
    }
    bool isDelta() const { return isDeltaBsdf(bsdf); }
    /// For glass and coatings, the transmitted branch followed for certain (world
    /// directions); nothing for other BSDFs or when nothing is transmitted.
    std::optional<DeltaTransmission> deltaTransmit(Vec3 woW, TransportMode mode) const {
        std::optional<DeltaTransmission> t;
        if (const auto* d = std::get_if<DielectricBsdf>(&bsdf))
            t = d->transmit(frame.toLocal(woW), mode);
        else if (const auto* c = std::get_if<CoatedBsdf>(&bsdf))
            t = c->transmit(frame.toLocal(woW), mode);
        if (t) t->wi = frame.toWorld(t->wi);
        return t;
    }
};

}  // namespace imphoton
