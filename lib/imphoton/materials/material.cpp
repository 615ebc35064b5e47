#include "imphoton/materials/material.h"

namespace imphoton {

Material Material::dielectric(float ior) {
    Material m = make(MaterialType::Dielectric, Rgb(0.f));
    m.ior = ior;
    return m;
}
Material Material::coated(Rgb r, Rgb t) {
    Material m = make(MaterialType::Coated, r);
    m.transmittance = t;
    return m;
}
Material Material::polarizer(Vec3 axis, float k1, double extinctionRatio) {
    Material m = make(MaterialType::Polarizer, Rgb(0.f));
    m.polarizationAxis = axis;
    m.transmittance = Rgb(k1);
    m.extinctionRatio = extinctionRatio;
    return m;
}
Material Material::coatedSP(double Rs, double Rp, double Ts, double Tp) {
    Material m =
        coated(Rgb(static_cast<float>((Rs + Rp) / 2)), Rgb(static_cast<float>((Ts + Tp) / 2)));
    m.reflectanceS = Rs, m.reflectanceP = Rp, m.transmittanceS = Ts, m.transmittanceP = Tp;
    return m;
}
Material Material::glossy(Rgb f0, float roughness) {
    Material m = make(MaterialType::Glossy, f0);
    m.roughness = roughness;
    return m;
}
Material Material::emitter(Rgb luminance, Rgb reflectance) {
    Material m = make(MaterialType::Emitter, reflectance);
    m.luminance = luminance;
    return m;
}

namespace {
Rgb lookupNearest(const ImageRgb& img, Vec2 uv) {
    // Texture v = 0 is the bottom of the image (OBJ/VTK convention); rows are stored top first.
    const float fu = uv.x - std::floor(uv.x), fv = uv.y - std::floor(uv.y);
    const int x = std::min(img.width - 1, static_cast<int>(fu * static_cast<float>(img.width)));
    const int y =
        std::min(img.height - 1, static_cast<int>((1.f - fv) * static_cast<float>(img.height)));
    return img.at(std::max(0, x), std::max(0, y));
}
}  // namespace

Rgb Material::emission(Vec2 uv, float cosOut) const {
    if (type != MaterialType::Emitter) return {};
    if (cosOut <= 0.f && !twoSided) return {};
    if (!texture) return luminance;
    const Rgb t = lookupNearest(*texture, uv);
    return luminance * (Rgb(blackLevel) + (1.f - blackLevel) * t);
}

Rgb Material::meanEmission() const {
    if (type != MaterialType::Emitter) return {};
    if (!texture || texture->empty()) return luminance;
    double s[3] = {0, 0, 0};
    for (const Rgb& p : texture->pixels)
        for (int c = 0; c < 3; ++c) s[c] += double{p[c]};
    const auto n = static_cast<double>(texture->pixels.size());
    const Rgb mean(static_cast<float>(s[0] / n), static_cast<float>(s[1] / n),
                   static_cast<float>(s[2] / n));
    return luminance * (Rgb(blackLevel) + (1.f - blackLevel) * mean);
}

// A material's BSDF does not depend on where it is evaluated (textures are emission's).
bool Material::isDelta() const {
    return isDeltaBsdf(bsdfAt({}));
}

bool Material::scattersDiffusely() const {
    const Bsdf b = bsdfAt({});
    return !isDeltaBsdf(b) && !isAbsorber(b) && !reflectance.isBlack();
}

Bsdf Material::bsdfAt(Vec2) const {
    switch (type) {
        case MaterialType::Diffuse:
            return DiffuseBsdf{reflectance};
        case MaterialType::Mirror:
            return MirrorBsdf{reflectance};
        case MaterialType::Dielectric:
            return DielectricBsdf{ior};
        case MaterialType::Coated:
            return CoatedBsdf{reflectance, transmittance};
        case MaterialType::Glossy:
            return GgxBsdf{reflectance, GgxDistribution{roughness}};
        case MaterialType::Emitter:
            if (reflectance.isBlack()) return AbsorberBsdf{};
            return DiffuseBsdf{reflectance};
        case MaterialType::Absorber:
            return AbsorberBsdf{};
        case MaterialType::Polarizer: {
            // Unpolarized light passes the mean of the principal transmittances.
            const float k2 = std::isinf(extinctionRatio)
                                 ? 0.f
                                 : transmittance[0] / static_cast<float>(extinctionRatio);
            return CoatedBsdf{Rgb(0.f), Rgb((transmittance[0] + k2) / 2)};
        }
    }
    return AbsorberBsdf{};
}

}  // namespace imphoton
