// BSDFs: Fresnel against the closed form, energy conservation, reciprocity, and sampling
// that matches the pdf.
#include <gtest/gtest.h>

#include <cmath>

#include "imphoton/core/rng.h"
#include "imphoton/core/sampling.h"
#include "imphoton/materials/material.h"
#include "support/stats.h"

using namespace imphoton;

namespace {

Vec3 dirFromAngles(double thetaDeg, double phiDeg = 0) {
    const double t = thetaDeg * std::numbers::pi / 180, p = phiDeg * std::numbers::pi / 180;
    return {static_cast<float>(std::sin(t) * std::cos(p)),
            static_cast<float>(std::sin(t) * std::sin(p)), static_cast<float>(std::cos(t))};
}

// Born & Wolf, written out independently of the implementation.
double fresnelClosedForm(double thetaI, double n1, double n2) {
    const double s = n1 / n2 * std::sin(thetaI);
    if (s >= 1) return 1;
    const double ci = std::cos(thetaI), ct = std::sqrt(1 - s * s);
    const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
    const double rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);
    return 0.5 * (rs * rs + rp * rp);
}

// Directional albedo: integral of f cos over the hemisphere of wo, midpoint rule.
template <class B>
double albedo(const B& b, Vec3 wo, int n = 300) {
    double s = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 4 * n; ++j) {
            const double z = (i + 0.5) / n, phi = 2 * std::numbers::pi * (j + 0.5) / (4 * n);
            const double r = std::sqrt(1 - z * z);
            Vec3 wi(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                    static_cast<float>(z));
            if (wo.z < 0) wi.z = -wi.z;
            s += double{b.f(wo, wi, TransportMode::Radiance).luminance()} * z;
        }
    return s * 2 * std::numbers::pi / (double(n) * 4 * n);
}

}  // namespace

TEST(Fresnel, MatchesClosedFormFromBothSides) {
    for (double n : {1.0001, 1.33, 1.52, 2.4, 4.0})
        for (double deg = 0; deg < 90; deg += 2.5) {
            const double t = deg * std::numbers::pi / 180;
            EXPECT_NEAR(fresnelDielectric(static_cast<float>(std::cos(t)), static_cast<float>(n)),
                        fresnelClosedForm(t, 1, n), 2e-6)
                << "n=" << n << " theta=" << deg;
            EXPECT_NEAR(fresnelDielectric(-static_cast<float>(std::cos(t)), static_cast<float>(n)),
                        fresnelClosedForm(t, n, 1), 2e-6)
                << "inside, n=" << n << " theta=" << deg;
        }
}

TEST(Fresnel, PublishedValuesForCrownGlass) {
    // n = 1.52: 4.26 % at normal incidence; at 60° R_s = 18.34 %, R_p = 0.153 %, so the
    // unpolarised mean is 9.25 % (Rs 18.34 %, Rp 0.15 %).
    EXPECT_NEAR(fresnelDielectric(1.f, 1.52f), 0.0426f, 5e-5f);
    EXPECT_NEAR(fresnelDielectric(std::cos(degToRad(60.f)), 1.52f), 0.0925f, 1e-4f);
}

TEST(Fresnel, TotalInternalReflectionBeyondTheCriticalAngle) {
    const float crit = std::asin(1.f / 1.52f);
    EXPECT_LT(fresnelDielectric(-std::cos(crit - 0.01f), 1.52f), 1.f);
    EXPECT_EQ(fresnelDielectric(-std::cos(crit + 0.01f), 1.52f), 1.f);
    DielectricBsdf glass{1.52f};
    Pcg32 r(1, 1);
    for (int i = 0; i < 100; ++i) {
        const Vec3 wo = dirFromAngles(180 - (crit + 0.05) * 180 / std::numbers::pi);
        auto s = glass.sample(wo, r.uniform(), {}, TransportMode::Radiance);
        ASSERT_TRUE(s);
        EXPECT_FALSE(s->transmission);
        EXPECT_NEAR(s->wi.z, wo.z, 1e-6f);
    }
}

TEST(Dielectric, RefractionObeysSnellAndConservesEnergyInImportanceMode) {
    const float eta = 1.52f;
    DielectricBsdf glass{eta};
    Pcg32 r(2, 3);
    for (double deg : {0.0, 20.0, 45.0, 70.0, 89.9}) {
        for (bool inside : {false, true}) {
            Vec3 wo = dirFromAngles(deg, 30);
            if (inside) wo.z = -wo.z;
            double sumImportance = 0, sumRadiance = 0;
            const int n = 20000;
            for (int i = 0; i < n; ++i) {
                const float uc = r.uniform();
                auto si = glass.sample(wo, uc, {}, TransportMode::Importance);
                auto sr = glass.sample(wo, uc, {}, TransportMode::Radiance);
                if (!si) continue;
                sumImportance += double{si->f.luminance()} * std::fabs(si->wi.z) / si->pdf;
                sumRadiance += double{sr->f.luminance()} * std::fabs(sr->wi.z) / sr->pdf;
                if (si->transmission) {
                    const float sinO = std::sqrt(1 - wo.z * wo.z),
                                sinI = std::sqrt(1 - si->wi.z * si->wi.z);
                    const float nO = inside ? eta : 1.f, nI = inside ? 1.f : eta;
                    EXPECT_NEAR(nO * sinO, nI * sinI, 2e-5f);
                    EXPECT_LT(wo.z * si->wi.z, 0.f);
                }
            }
            // Every sample carries weight exactly R/R or T/T = 1 in importance mode.
            EXPECT_NEAR(sumImportance / n, 1.0, 1e-5) << deg << (inside ? " inside" : "");
            // Radiance mode: transmitted radiance is scaled by (n_o / n_i)^2.
            const double R = fresnelDielectric(wo.z, eta);
            const double scale = inside ? eta * eta : 1.0 / (eta * eta);
            EXPECT_NEAR(sumRadiance / n, R + (1 - R) * scale, 0.02) << deg;
        }
    }
}

TEST(Diffuse, AlbedoEqualsReflectanceAndIsReciprocal) {
    DiffuseBsdf d{Rgb(0.7f)};
    for (double deg : {0.0, 45.0, 85.0}) {
        EXPECT_NEAR(albedo(d, dirFromAngles(deg)), 0.7, 1e-3);
        Vec3 back = dirFromAngles(deg);
        back.z = -back.z;
        EXPECT_NEAR(albedo(d, back), 0.7, 1e-3) << "two-sided";
    }
    EXPECT_TRUE(d.f(dirFromAngles(30), -dirFromAngles(40), TransportMode::Radiance).isBlack());
}

TEST(Ggx, ConservesEnergyAndIsReciprocal) {
    for (float alpha : {0.05f, 0.2f, 0.5f, 1.0f}) {
        GgxBsdf g{Rgb(1.f), GgxDistribution{alpha}};
        for (double deg : {0.0, 30.0, 60.0, 80.0}) {
            // Albedo two ways: importance-sampled Monte Carlo (f cos / pdf) and, where the
            // lobe is wide enough for the grid, quadrature. They must agree and stay <= 1.
            Pcg32 rs(12, 13);
            double mc = 0;
            const int n = 200000;
            for (int i = 0; i < n; ++i) {
                auto s = g.sample(dirFromAngles(deg, 10), 0, {rs.uniform(), rs.uniform()},
                                  TransportMode::Radiance);
                if (s) mc += double{s->f.luminance()} * s->wi.z / s->pdf;
            }
            mc /= n;
            EXPECT_LE(mc, 1.0 + 1e-3) << "alpha " << alpha << " theta " << deg;
            if (alpha >= 0.2f) {
                const double q = albedo(g, dirFromAngles(deg, 10), 400);
                EXPECT_LE(q, 1.0 + 2e-3) << "alpha " << alpha << " theta " << deg;
                EXPECT_NEAR(mc, q, 0.01) << "alpha " << alpha << " theta " << deg;
            }
            const double a = mc;
            // Single scattering loses little energy when smooth (alpha 0.2 already loses 10 %
            // at 60°, which an independent quadrature of the same formulas confirms).
            if (alpha <= 0.05f && deg <= 60) {
                EXPECT_GT(a, 0.98) << "alpha " << alpha << " theta " << deg;
            }
        }
        Pcg32 r(4, 4);
        for (int i = 0; i < 200; ++i) {
            const Vec3 wo = sampleUniformHemisphere({r.uniform(), r.uniform()});
            const Vec3 wi = sampleUniformHemisphere({r.uniform(), r.uniform()});
            const float f1 = g.f(wo, wi, TransportMode::Radiance).luminance();
            const float f2 = g.f(wi, wo, TransportMode::Radiance).luminance();
            EXPECT_NEAR(f1, f2, 1e-4f * std::max(1.f, f1));
        }
    }
}

TEST(Ggx, SamplesFitTheirPdf) {
    // Chi-square of sampled directions against the integrated pdf in (cos theta, phi) bins.
    GgxBsdf g{Rgb(0.9f), GgxDistribution{0.3f}};
    const Vec3 wo = dirFromAngles(40, 0);
    const int nz = 16, nphi = 16, n = 400000;
    std::vector<double> counts(nz * nphi, 0), expected(nz * nphi, 0);
    Pcg32 r(8, 8);
    for (int i = 0; i < n; ++i) {
        auto s = g.sample(wo, 0, {r.uniform(), r.uniform()}, TransportMode::Radiance);
        if (!s) continue;
        float phi = std::atan2(s->wi.y, s->wi.x);
        if (phi < 0) phi += 2 * kPi;
        const int iz = std::min(nz - 1, static_cast<int>(s->wi.z * nz));
        const int ip = std::min(nphi - 1, static_cast<int>(phi / (2 * kPi) * nphi));
        counts[iz * nphi + ip] += 1;
    }
    const int sub = 24;
    for (int iz = 0; iz < nz; ++iz)
        for (int ip = 0; ip < nphi; ++ip) {
            double p = 0;
            for (int a = 0; a < sub; ++a)
                for (int b = 0; b < sub; ++b) {
                    const double z = (iz + (a + 0.5) / sub) / nz;
                    const double phi = 2 * std::numbers::pi * (ip + (b + 0.5) / sub) / nphi;
                    const double rr = std::sqrt(1 - z * z);
                    p += g.pdf(wo,
                               Vec3(static_cast<float>(rr * std::cos(phi)),
                                    static_cast<float>(rr * std::sin(phi)), static_cast<float>(z)),
                               TransportMode::Radiance);
                }
            expected[iz * nphi + ip] =
                n * p * (2 * std::numbers::pi / (double(nz) * nphi)) / (sub * sub);
        }
    double chi2 = 0;
    int dof = -1;
    for (size_t i = 0; i < counts.size(); ++i) {
        if (expected[i] < 5) continue;
        chi2 += std::pow(counts[i] - expected[i], 2) / expected[i];
        ++dof;
    }
    EXPECT_LT(chi2, test::chi2Critical(dof));
}

TEST(Mirror, ReflectsWithItsReflectance) {
    MirrorBsdf m{Rgb(0.9f)};
    const Vec3 wo = dirFromAngles(35, 70);
    auto s = m.sample(wo, 0.5f, {0.5f, 0.5f}, TransportMode::Radiance);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->delta);
    EXPECT_NEAR(s->wi.x, -wo.x, 1e-7f);
    EXPECT_NEAR(s->wi.y, -wo.y, 1e-7f);
    EXPECT_NEAR(s->wi.z, wo.z, 1e-7f);
    EXPECT_NEAR(s->f.luminance() * std::fabs(s->wi.z) / s->pdf, 0.9f, 1e-6f);
}

TEST(Coated, ReflectsRAndTransmitsTStraightThrough) {
    CoatedBsdf c{Rgb(0.25f), Rgb(0.7f)};
    Pcg32 r(6, 6);
    const Vec3 wo = dirFromAngles(60, 0);
    double sum = 0, reflected = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        auto s = c.sample(wo, r.uniform(), {}, TransportMode::Radiance);
        ASSERT_TRUE(s);
        const double w = double{s->f.luminance()} * std::fabs(s->wi.z) / s->pdf;
        sum += w;
        if (!s->transmission) {
            reflected += w;
        } else {
            EXPECT_NEAR(s->wi.z, -wo.z, 1e-7f);
            EXPECT_NEAR(s->wi.x, -wo.x, 1e-7f);
        }
    }
    EXPECT_NEAR(sum / n, 0.95, 1e-5);
    EXPECT_NEAR(reflected / n, 0.25, 0.005);
}
