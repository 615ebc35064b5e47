// The method registry: names, the choice behind "auto", the passes each method declares.
#include <gtest/gtest.h>

#include <algorithm>

#include "imphoton/core/error.h"
#include "imphoton/render/method_registry.h"

using namespace imphoton;

TEST(MethodRegistry, ListsEveryMethodOnceAndFindsThemByName) {
    EXPECT_EQ(methodNameList(), "auto, pt, pm or cpim");
    EXPECT_EQ(methodNameList(false), "pt, pm or cpim");
    for (const Method* m : methods()) {
        EXPECT_EQ(findMethod(m->name), m);
        EXPECT_TRUE(isMethodName(m->name));
        ASSERT_NE(m->make(), nullptr) << m->name;
    }
    EXPECT_EQ(findMethod("auto"), nullptr);
    EXPECT_TRUE(isMethodName("auto"));
    EXPECT_FALSE(isMethodName("bdpt"));
    EXPECT_EQ(makeIntegrator("bdpt"), nullptr);
}

TEST(MethodRegistry, AutoChoosesFromTheTransportAndSaysWhy) {
    TransportAnalysis t;
    t.caustics = false;
    t.indirect = false;
    t.causticsReason = "no delta surface";
    t.indirectReason = "one convex diffuse object";
    MethodChoice c = chooseMethod("auto", t);
    EXPECT_EQ(c.method->name, "pt");
    EXPECT_NE(c.reason.find("path tracing only"), std::string::npos) << c.reason;
    t.indirect = true;
    EXPECT_EQ(chooseMethod("auto", t).method->name, "cpim");
    t.caustics = true;
    c = chooseMethod("auto", t);
    EXPECT_EQ(c.method->name, "cpim");
    EXPECT_EQ(c.reason.rfind("auto: caustics are possible", 0), 0u) << c.reason;
    c = chooseMethod("pm", t);
    EXPECT_EQ(c.method->name, "pm");
    EXPECT_EQ(c.reason, "requested");
    try {
        chooseMethod("bdpt", t);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "render.method: unknown method 'bdpt' (expected auto, pt, pm or cpim)");
    }
}

TEST(MethodRegistry, PhotonPassesRunOnlyWhereTheSceneNeedsThem) {
    TransportAnalysis t;
    t.caustics = false;
    t.indirect = true;
    t.causticsReason = "no delta surface";
    t.indirectReason = "two diffuse surfaces";
    PhotonSettings settings;
    auto ran = [&](const char* method, const char* pass) {
        for (const PassInfo& p : findMethod(method)->passes(t, settings))
            if (p.name == pass) return p.ran;
        ADD_FAILURE() << method << " has no pass " << pass;
        return false;
    };
    EXPECT_FALSE(ran("cpim", "caustic_map"));
    EXPECT_TRUE(ran("cpim", "imphoton_map"));
    EXPECT_TRUE(ran("pm", "photon_map"));
    EXPECT_FALSE(ran("pt", "caustic_map"));
    // The guide needs a light at infinity and to be asked for (auto leaves it off).
    settings.guideLightPaths = LightGuide::On;
    EXPECT_FALSE(ran("cpim", "guide"));
    t.lightsAtInfinity = true;
    EXPECT_TRUE(ran("cpim", "guide"));
    settings.guideLightPaths = LightGuide::Off;
    EXPECT_FALSE(ran("cpim", "guide"));
    settings.guideLightPaths = LightGuide::Auto;
    EXPECT_FALSE(ran("cpim", "guide"));
    settings.guideLightPaths = LightGuide::On;
    t.indirect = false;
    EXPECT_FALSE(ran("cpim", "guide"));
    EXPECT_FALSE(ran("cpim", "continuation"));
    EXPECT_FALSE(ran("pm", "photon_map"));
}

TEST(MethodRegistry, EachMethodLogsItsOwnStatistics) {
    PhaseStats s;
    s.imphotons = 7;
    s.photons = 5;
    auto keys = [&](const char* method) {
        std::vector<std::string> k;
        for (const PhaseStat& p : findMethod(method)->phaseStats(s, 2.0)) k.push_back(p.key);
        return k;
    };
    auto has = [](const std::vector<std::string>& k, const char* key) {
        return std::find(k.begin(), k.end(), key) != k.end();
    };
    EXPECT_EQ(keys("pt"), std::vector<std::string>{"steps.backward_s"});
    EXPECT_TRUE(has(keys("pm"), "photons"));
    EXPECT_FALSE(has(keys("pm"), "imphotons"));
    EXPECT_TRUE(has(keys("cpim"), "imphotons"));
    EXPECT_TRUE(has(keys("cpim"), "camera_continues"));
    EXPECT_FALSE(has(keys("cpim"), "photons"));
    // pt's camera pass is the whole phase.
    EXPECT_EQ(std::get<double>(findMethod("pt")->phaseStats(s, 2.0).front().value), 2.0);
}
