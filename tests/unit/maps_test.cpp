// The spatial maps against brute force: every point within the radius is found exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "imphoton/core/rng.h"
#include "imphoton/maps/imphoton_map.h"
#include "imphoton/maps/oct.h"
#include "imphoton/maps/photon_map.h"

using namespace imphoton;

TEST(PhotonMap, FindsExactlyThePhotonsWithinTheRadius) {
    Pcg32 r(1, 2);
    PhotonMap map;
    std::vector<Vec3> pts;
    for (int i = 0; i < 20000; ++i) {
        // Clustered and spread points, negative coordinates included.
        const float s = i % 3 == 0 ? 0.05f : 4.f;
        const Vec3 p{s * (r.uniform() - 0.5f), s * (r.uniform() - 0.5f), s * (r.uniform() - 0.5f)};
        pts.push_back(p);
        map.add(p, Photon{Rgb(static_cast<float>(i)), 0, 0});
    }
    map.build(0.05f);
    for (int q = 0; q < 300; ++q) {
        const Vec3 c{4.f * (r.uniform() - 0.5f), 4.f * (r.uniform() - 0.5f),
                     4.f * (r.uniform() - 0.5f)};
        const float rad = q % 2 ? 0.02f : 0.4f;  // smaller and much larger than the cell
        std::vector<int> found, expected;
        map.forEachWithin(c, rad, [&](uint32_t, const Photon& ph) {
            found.push_back(static_cast<int>(ph.flux.r));
        });
        for (int i = 0; i < static_cast<int>(pts.size()); ++i)
            if (lengthSquared(pts[i] - c) < rad * rad) expected.push_back(i);
        std::sort(found.begin(), found.end());
        EXPECT_EQ(found, expected) << "query " << q;
    }
}

TEST(ImphotonMap, FindsExactlyTheSpheresContainingThePoint) {
    Pcg32 r(3, 4);
    ImphotonMap map;
    std::vector<std::pair<Vec3, float>> spheres;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 c{2.f * r.uniform(), 2.f * r.uniform(), 0.1f * r.uniform()};
        const float rad = 0.001f * std::pow(300.f, r.uniform());  // three decades of radius
        spheres.push_back({c, rad});
        Imphoton rec{};
        rec.pixel = static_cast<uint32_t>(i);
        map.add(c, rad, rec);
    }
    map.build();
    for (int q = 0; q < 2000; ++q) {
        const Vec3 p{2.f * r.uniform(), 2.f * r.uniform(), 0.1f * r.uniform()};
        std::vector<uint32_t> found, expected;
        map.forEachContaining(p, [&](uint32_t i) {
            // build() reorders the spheres: each record must keep its own radius.
            EXPECT_EQ(map.radius(i), spheres[map.record(i).pixel].second);
            found.push_back(map.record(i).pixel);
        });
        for (uint32_t i = 0; i < spheres.size(); ++i)
            if (lengthSquared(spheres[i].first - p) < spheres[i].second * spheres[i].second)
                expected.push_back(i);
        std::sort(found.begin(), found.end());
        EXPECT_EQ(found, expected) << "query " << q;
    }
}

TEST(Oct, UnitVectorsSurviveEncodingWithin1e4Rad) {
    Pcg32 r(5, 6);
    for (int i = 0; i < 10000; ++i) {
        const float z = 2.f * r.uniform() - 1.f, phi = 2.f * kPi * r.uniform();
        const float s = std::sqrt(std::max(0.f, 1.f - z * z));
        const Vec3 v{s * std::cos(phi), s * std::sin(phi), z};
        const Vec3 d = decodeOct(encodeOct(v));
        EXPECT_LT(length(v - d), 1e-4f);  // the chord: acos of a float dot cannot resolve 1e-4
    }
}
