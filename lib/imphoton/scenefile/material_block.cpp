// "materials": named materials (diffuse, mirror, dielectric, coated, glossy, emitter, absorber,
// polarizer).
#include "imphoton/core/error.h"
#include "imphoton/io/png.h"
#include "imphoton/scenefile/blocks.h"

namespace imphoton::scenefile::detail {

Material parseMaterial(Node n, const std::string& name, const ParseContext& ctx) {
    const std::string type = n.string("type");
    Material m;
    if (type == "diffuse") {
        m = Material::diffuse(n.rgb("reflectance", 0, 1));
    } else if (type == "mirror") {
        m = Material::mirror(n.rgb("reflectance", 0, 1, Rgb(1.f)));
    } else if (type == "dielectric") {
        const double ior = n.number("ior", 1.5);
        if (!(ior > 1)) n.failAt(n.keyPath("ior"), "must be > 1");
        m = Material::dielectric(static_cast<float>(ior));
    } else if (type == "coated" && (n.has("reflectance_s") || n.has("reflectance_p"))) {
        // A coating that treats s and p light apart: the four figures, grey.
        for (const char* k : {"reflectance", "transmittance"})
            if (n.has(k))
                n.failAt(n.keyPath(k),
                         "not allowed with reflectance_s/_p (the unpolarized "
                         "figures are their means)");
        auto fraction = [&](const char* k) {
            const double v = n.has(k) ? n.number(k) : 0.0;
            if (!(v >= 0 && v <= 1)) n.failAt(n.keyPath(k), "must be in [0, 1]");
            return v;
        };
        const double Rs = fraction("reflectance_s"), Rp = fraction("reflectance_p");
        const double Ts = fraction("transmittance_s"), Tp = fraction("transmittance_p");
        if (Rs + Ts > 1 + 1e-9) n.fail("reflectance_s + transmittance_s must not exceed 1");
        if (Rp + Tp > 1 + 1e-9) n.fail("reflectance_p + transmittance_p must not exceed 1");
        m = Material::coatedSP(Rs, Rp, Ts, Tp);
    } else if (type == "coated") {
        const Rgb r = n.rgb("reflectance", 0, 1), t = n.rgb("transmittance", 0, 1);
        for (int i = 0; i < 3; ++i)
            if (r[i] + t[i] > 1.f + 1e-6f) n.fail("reflectance + transmittance must not exceed 1");
        m = Material::coated(r, t);
    } else if (type == "polarizer") {
        // An ideal sheet polarizer (no thickness, no reflection): E along the axis, projected
        // across each ray, passes `transmittance`; across it, transmittance / extinction_ratio.
        const PolarizerKeys k = parsePolarizerKeys(n);
        m = Material::polarizer(toFloat(k.axis), static_cast<float>(k.transmittance),
                                k.extinctionRatio);
    } else if (type == "glossy") {
        const double rough = n.number("roughness", 0.2);
        if (!(rough > 0 && rough <= 1)) n.failAt(n.keyPath("roughness"), "must be in (0, 1]");
        m = Material::glossy(n.rgb("reflectance", 0, 1, Rgb(0.9f)), static_cast<float>(rough));
    } else if (type == "emitter") {
        m = Material::emitter(n.rgb("luminance", 0, kInf), n.rgb("reflectance", 0, 1, Rgb(0.f)));
        m.twoSided = n.boolean("two_sided", false);
        if (n.has("polarization")) {
            // Linearly polarized emission: E along the axis projected across each ray.
            Node p = n.child("polarization");
            const Vec3d axis = p.vec3("axis");
            if (!(length(axis) > 0)) p.failAt(p.keyPath("axis"), "must not be zero");
            const double degree = p.number("degree", 1.0);
            if (!(degree >= 0 && degree <= 1)) p.failAt(p.keyPath("degree"), "must be in [0, 1]");
            p.finish();
            m.polarizationAxis = toFloat(normalize(axis));
            m.polarizationDegree = static_cast<float>(degree);
        }
        m.blackLevel = static_cast<float>(n.number("black_level", 0.0));
        if (m.blackLevel < 0 || m.blackLevel > 1)
            n.failAt(n.keyPath("black_level"), "must be in [0, 1]");
        if (n.has("texture")) {
            const std::string file = ctx.resolve(n.string("texture"));
            try {
                m.texture = std::make_shared<ImageRgb>(io::readImage(file));
            } catch (const InputError& e) {
                n.failAt(n.keyPath("texture"), e.what());
            }
        }
    } else if (type == "absorber") {
    } else {
        n.failAt(
            n.keyPath("type"),
            "unknown material type '" + type +
                "' (expected diffuse, mirror, dielectric, coated, glossy, emitter, absorber or "
                "polarizer)");
    }
    m.name = name;
    n.finish();
    return m;
}

}  // namespace imphoton::scenefile::detail
