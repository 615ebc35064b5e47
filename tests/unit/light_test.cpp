// Lights: sampled estimates of illuminance against closed forms and numerical integration.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "imphoton/core/rng.h"
#include "imphoton/lights/light.h"
#include "imphoton/lights/light_selector.h"

using namespace imphoton;

namespace {
// Monte Carlo illuminance E = E[L max(0, n.wi) / pdf] on a receiver with normal n at p.
template <class L>
double illuminance(const L& light, Vec3 p, Vec3 n, int samples, uint64_t seed = 1) {
    Pcg32 r(seed, 11);
    double s = 0;
    for (int i = 0; i < samples; ++i) {
        auto ls = light.sampleLi(p, {r.uniform(), r.uniform()});
        if (!ls || ls->pdf <= 0) continue;
        s += double{ls->L.luminance()} * std::max(0.f, dot(n, ls->wi)) / ls->pdf;
    }
    return s / samples;
}

// Quadrature over an environment map's sphere: f(w, dOmega) at sub x sub points a pixel.
template <class F>
void overSphere(const ImageRgb& img, F f, int sub = 8) {
    for (int y = 0; y < img.height * sub; ++y)
        for (int x = 0; x < img.width * sub; ++x) {
            const Vec2 uv{(x + 0.5f) / (img.width * sub), (y + 0.5f) / (img.height * sub)};
            f(EnvMapLight::directionOf(uv), 2 * std::numbers::pi * std::numbers::pi *
                                                std::sin(std::numbers::pi * uv.y) /
                                                (double(img.width) * sub * img.height * sub));
        }
}
}  // namespace

TEST(Sun, NormalIlluminanceAndDiskLuminance) {
    const SunLight sun = SunLight::make(normalize(Vec3(0.3f, 0.2f, 0.9f)), Rgb(100000.f), 0.533);
    // E_n = L pi sin^2(a) for a uniform disk: 100 klx gives ~1.45e9 cd/m².
    const double a = 0.5 * 0.533 * std::numbers::pi / 180;
    EXPECT_NEAR(sun.radiance.luminance(), 100000 / (std::numbers::pi * std::sin(a) * std::sin(a)),
                1e3);
    EXPECT_NEAR(illuminance(sun, {}, sun.direction, 20000), 100000.0, 10.0);
    // On a horizontal plane: E_n cos(zenith).
    EXPECT_NEAR(illuminance(sun, {}, {0, 0, 1}, 20000), 100000.0 * sun.direction.z, 20.0);
    // Sampled directions lie in the disk and the pdf is consistent.
    Pcg32 r(2, 2);
    for (int i = 0; i < 1000; ++i) {
        auto ls = sun.sampleLi({}, {r.uniform(), r.uniform()});
        ASSERT_TRUE(ls);
        EXPECT_TRUE(sun.inDisk(ls->wi));
        EXPECT_FLOAT_EQ(sun.pdfLi(ls->wi), ls->pdf);
    }
    EXPECT_FALSE(sun.inDisk(normalize(Vec3(0, 0, 1))));
}

TEST(UniformSky, HorizontalAndVerticalIlluminance) {
    UniformSkyLight sky{Rgb(5000.f)};
    // Horizontal: E = pi L exactly (every cosine-weighted sample carries pi L).
    EXPECT_NEAR(illuminance(sky, {}, {0, 0, 1}, 1000), std::numbers::pi * 5000, 1e-2);
    // Vertical: half the hemisphere is sky, E = pi L / 2.
    EXPECT_NEAR(illuminance(sky, {}, {1, 0, 0}, 400000), std::numbers::pi * 5000 / 2, 0.01 * 7854);
}

TEST(EnvMap, PdfIntegratesToOneAndImportanceSamplingIsUnbiased) {
    auto img = std::make_shared<ImageRgb>();
    img->width = 64;
    img->height = 32;
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < img->width; ++x) {
            float v = 10.f + 5.f * static_cast<float>(x) / 64.f;
            if (x == 10 && y == 8)
                v = 1e5f;  // a small bright spot: the case importance sampling is for
            img->pixels.push_back(Rgb(v, 0.5f * v, 0.25f * v));
        }
    EnvMapLight env(img, 2.f);
    // Reference: horizontal illuminance by quadrature over the pixels.
    double eRef = 0, pdfIntegral = 0;
    overSphere(*img, [&](Vec3 w, double dOmega) {
        eRef += double{env.Le(w).luminance()} * std::max(0.f, w.z) * dOmega;
        pdfIntegral += double{env.pdfLi(w)} * dOmega;
    });
    EXPECT_NEAR(pdfIntegral, 1.0, 2e-3);
    EXPECT_NEAR(illuminance(env, {}, {0, 0, 1}, 200000), eRef, 0.01 * eRef);
    Pcg32 r(3, 3);
    for (int i = 0; i < 500; ++i) {
        auto ls = env.sampleLi({}, {r.uniform(), r.uniform()});
        ASSERT_TRUE(ls);
        EXPECT_NEAR(env.pdfLi(ls->wi), ls->pdf, 2e-3f * ls->pdf);
    }
}

TEST(EnvMap, TowardAReceiverEachHalfIsDrawnByItsShareOfTheIrradiance) {
    // A sky of 1000 cd/m² over a ground half of 800 cd/m² (a CIE sky image over a ground of
    // reflectance 0.15 is about that balanced), with a brighter patch in each half.
    auto img = std::make_shared<ImageRgb>();
    img->width = 32;
    img->height = 16;
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < img->width; ++x) {
            float v = y < 8 ? 1000.f : 800.f;
            if ((x == 5 && y == 3) || (x == 20 && y == 12)) v *= 20.f;
            img->pixels.push_back(Rgb(v));
        }
    const EnvMapLight env(img, 1.f);
    auto quadrature = [&](Vec3 n, double* pdfIntegral) {
        double e = 0, pdf = 0;
        overSphere(*img, [&](Vec3 w, double dOmega) {
            e += double{env.Le(w).luminance()} * std::max(0.f, dot(n, w)) * dOmega;
            pdf += double{env.pdfLi(w, n)} * dOmega;
        });
        *pdfIntegral = pdf;
        return e;
    };
    for (const Vec3 n :
         {Vec3(0, 0, 1), Vec3(0, 0, -1), normalize(Vec3(1, 0, 0.3f)), Vec3(0, 1, 0)}) {
        double pdfIntegral;
        const double eRef = quadrature(n, &pdfIntegral);
        EXPECT_NEAR(pdfIntegral, 1.0, 2e-3) << "n " << n.x << " " << n.y << " " << n.z;
        // Unbiased, and consistent with pdfLi(w, n).
        Pcg32 r(5, 7);
        const int N = 200000;
        double s = 0, s2 = 0, sFull = 0, s2Full = 0;
        for (int i = 0; i < N; ++i) {
            const Vec2 u{r.uniform(), r.uniform()};
            if (auto ls = env.sampleLi({}, n, u); ls && ls->pdf > 0) {
                if (i < 500) {
                    EXPECT_NEAR(env.pdfLi(ls->wi, n), ls->pdf, 2e-3f * ls->pdf);
                }
                const double v =
                    double{ls->L.luminance()} * std::max(0.f, dot(n, ls->wi)) / ls->pdf;
                s += v, s2 += v * v;
            }
            if (auto ls = env.sampleLi({}, u); ls && ls->pdf > 0) {
                const double v =
                    double{ls->L.luminance()} * std::max(0.f, dot(n, ls->wi)) / ls->pdf;
                sFull += v, s2Full += v * v;
            }
        }
        const double mean = s / N, var = s2 / N - mean * mean;
        const double varFull = s2Full / N - (sFull / N) * (sFull / N);
        EXPECT_NEAR(mean, eRef, 4 * std::sqrt(var / N)) << "n.z " << n.z;
        // Facing up or down the other half is wasted on the whole image's draw; the halves
        // drawn by share spend at most 5 % of the samples there (measured: 0.29 and 0.20 of
        // the variance).
        if (std::fabs(n.z) == 1.f) {
            EXPECT_LT(var, 0.6 * varFull) << "n.z " << n.z << ": " << var / varFull;
        }
    }
    // The shares: facing up, the upper half but for kMinHalf; on a wall, by the halves' sums.
    EXPECT_FLOAT_EQ(env.upperShare({0, 0, 1}), 1.f - EnvMapLight::kMinHalf);
    EXPECT_FLOAT_EQ(env.upperShare({0, 0, -1}), EnvMapLight::kMinHalf);
    double half[2] = {0, 0};
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < img->width; ++x)
            half[y < 8 ? 0 : 1] += double{img->at(x, y).luminance()} *
                                   std::sin(std::numbers::pi * (y + 0.5) / img->height);
    EXPECT_NEAR(env.upperShare({1, 0, 0}), half[0] / (half[0] + half[1]), 1e-5);
}

TEST(AreaLight, RectangleIlluminanceMatchesConfigurationFactor) {
    // A Lambertian rectangle a x b at height h, receiver below one corner, facing up:
    // E = pi L F with F = 1/(2 pi) [A/sqrt(1+A²) atan(B/sqrt(1+A²)) + B/sqrt(1+B²)
    // atan(A/sqrt(1+B²))].
    const double a = 0.6, b = 0.4, h = 0.5, L = 1000;
    TriangleMesh mesh;
    mesh.positions = {
        {0, 0, 0.5f}, {0, 0.4f, 0.5f}, {0.6f, 0.4f, 0.5f}, {0.6f, 0, 0.5f}};  // normal -z
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    Material m = Material::emitter(Rgb(static_cast<float>(L)));
    AreaLight light(&mesh, &m);
    const double A = a / h, B = b / h;
    const double F = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                      B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                     (2 * std::numbers::pi);
    const double eRef = std::numbers::pi * L * F;
    EXPECT_NEAR(illuminance(light, {0, 0, 0}, {0, 0, 1}, 400000), eRef, 0.005 * eRef);
    EXPECT_NEAR(light.power(), std::numbers::pi * a * b * L, 1e-3);
    // Nothing is emitted backward: a receiver above the rectangle gets no light.
    EXPECT_EQ(illuminance(light, {0.3f, 0.2f, 1.f}, {0, 0, -1}, 1000), 0.0);
}

TEST(AreaLight, SphereIsSampledOverItsVisibleCap) {
    // A Lambertian sphere of luminance L and radius r at distance d: E = pi L r²/d² cos(beta)
    // on a receiver tilted by beta while the whole cap stays above its horizon. Cone sampling
    // draws only visible points, so on a receiver facing the centre each sample's estimate
    // L cos(theta) / pdf varies by less than 1 - cos(theta_max).
    const Sphere sphere{{0.2f, -0.1f, 1.f}, 0.05f};
    const double L = 38000;
    Material m = Material::emitter(Rgb(static_cast<float>(L)));
    AreaLight light(&sphere, &m);
    for (const double d : {0.06, 0.5, 5.0, 500.0}) {  // 500 m: the small-angle branch
        const Vec3 axis = normalize(Vec3(0.3f, 0.5f, -0.8f));
        const Vec3 p = sphere.center - axis * static_cast<float>(d);
        const double sin2 = sqr(sphere.radius) / (d * d);
        const double eRef = std::numbers::pi * L * sin2;
        Pcg32 r(7, 3);
        double sum = 0, sum2 = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) {
            const auto ls = light.sampleLi(p, {r.uniform(), r.uniform()});
            ASSERT_TRUE(ls) << "d = " << d;
            // On the sphere and facing p, i.e. on the cap p sees.
            EXPECT_NEAR(length(ls->pLight - sphere.center), sphere.radius, 1e-5f);
            EXPECT_GT(dot(ls->nLight, -ls->wi), 0.f);
            EXPECT_NEAR(light.pdfLi(p, ls->pLight, ls->nLight), ls->pdf, 1e-4f * ls->pdf);
            const double e = double{ls->L.luminance()} * dot(axis, ls->wi) / ls->pdf;
            sum += e;
            sum2 += e * e;
        }
        const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
        EXPECT_NEAR(mean, eRef, 4 * sd / std::sqrt(n) + 1e-4 * eRef) << "d = " << d;
        EXPECT_LT(sd, (1 - std::sqrt(1 - sin2)) * eRef + 1e-6 * eRef) << "d = " << d;
        if (d >= 0.5) {
            // Tilted by 40°: cos(beta) law (the cap stays above the horizon).
            const Vec3 t = normalize(cross(axis, Vec3(0, 0, 1)));
            const float beta = 40.f * kPi / 180.f;
            const Vec3 n = axis * std::cos(beta) + t * std::sin(beta);
            EXPECT_NEAR(illuminance(light, p, n, 40000), eRef * std::cos(beta), 2e-3 * eRef)
                << "d = " << d;
        }
    }
    // From inside, area sampling: a one-sided lamp shows its back (dark); a two-sided shell
    // around the receiver gives E = pi L.
    const Vec3 inside = sphere.center + Vec3(0.01f, 0, 0);
    EXPECT_EQ(illuminance(light, inside, {0, 0, 1}, 1000), 0.0);
    Material m2 = m;
    m2.twoSided = true;
    AreaLight shell(&sphere, &m2);
    EXPECT_NEAR(illuminance(shell, inside, {0, 0, 1}, 200000), std::numbers::pi * L,
                0.01 * std::numbers::pi * L);
}

TEST(PointLight, InverseSquareLaw) {
    PointLight p{{0, 0, 2}, Rgb(100.f)};
    auto ls = p.sampleLi({0, 0, 0}, {});
    ASSERT_TRUE(ls);
    EXPECT_FLOAT_EQ(ls->L.luminance(), 25.f);
    EXPECT_TRUE(ls->delta);
    EXPECT_NEAR(p.power(), 4 * std::numbers::pi * 100, 1e-3);
}

TEST(SpotLight, FullInsideInnerConeAndDarkOutside) {
    SpotLight s{
        {0, 0, 1}, {0, 0, -1}, Rgb(50.f), std::cos(degToRad(20.f)), std::cos(degToRad(30.f))};
    EXPECT_FLOAT_EQ(s.sampleLi({0, 0, 0}, {})->L.luminance(), 50.f);
    EXPECT_FALSE(s.sampleLi({5, 0, 0}, {}).has_value());
    const float mid = s.sampleLi({std::tan(degToRad(25.f)), 0, 0}, {})->L.luminance();
    EXPECT_GT(mid, 0.f);
    EXPECT_LT(mid, 50.f);
}

TEST(DirectLightSelector, PmfSumsToOneMatchesSamplesAndFavoursTheNearLamp) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 3}, {1, 0, 3}, {1, 1, 3}};
    mesh.triangles = {{0, 1, 2}};
    Material m = Material::emitter(Rgb(100.f));
    std::vector<Light> lights = {PointLight{{0, 0, 1}, Rgb(50.f)}, UniformSkyLight{Rgb(1000.f)},
                                 SunLight::make({0, 0, 1}, Rgb(1e5f), 0.533), AreaLight(&mesh, &m)};
    Distribution1D byPower({1, 1, 1, 1});
    DirectLightSelector sel(&lights, &byPower);
    const Vec3 p{0.1f, 0.2f, 0.f};
    double total = 0;
    for (size_t i = 0; i < lights.size(); ++i) {
        EXPECT_GT(sel.pmf(p, i), 0.f) << "a light that can contribute must be sampled";
        total += sel.pmf(p, i);
    }
    EXPECT_NEAR(total, 1.0, 1e-6);
    // The sun (1e5 lx) outweighs a 50 cd lamp 1 m away (50 lx) ...
    EXPECT_GT(sel.pmf(p, 2), sel.pmf(p, 0));
    // ... but 1 cm from the lamp, the lamp (5e5 lx) wins.
    EXPECT_GT(sel.pmf({0, 0, 0.99f}, 0), sel.pmf({0, 0, 0.99f}, 2));
    std::vector<int> counts(lights.size(), 0);
    Pcg32 r(4, 5);
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        float pmf;
        const size_t i = sel.sample(p, r.uniform(), &pmf);
        EXPECT_FLOAT_EQ(pmf, sel.pmf(p, i));
        ++counts[i];
    }
    for (size_t i = 0; i < lights.size(); ++i)
        EXPECT_NEAR(counts[i] / double(n), sel.pmf(p, i), 5 * std::sqrt(sel.pmf(p, i) / n) + 1e-4);
}
