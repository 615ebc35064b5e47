// The plan blocks of the phase loop and the messages between ranks (render/phase_wire.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "imphoton/render/phase_wire.h"
#include "imphoton/render/renderer.h"

using namespace imphoton;

TEST(PlanBlocks, DoubleUpTo64PhasesThenStayThere) {
    EXPECT_EQ(planBlockEnd(0), 1u);
    EXPECT_EQ(planBlockEnd(1), 2u);
    EXPECT_EQ(planBlockEnd(2), 4u);
    EXPECT_EQ(planBlockEnd(3), 4u);
    EXPECT_EQ(planBlockEnd(4), 8u);
    EXPECT_EQ(planBlockEnd(33), 64u);
    EXPECT_EQ(planBlockEnd(63), 64u);
    EXPECT_EQ(planBlockEnd(64), 128u);
    EXPECT_EQ(planBlockEnd(200), 256u);
    // Every phase lies in exactly one block: the blocks tile the phases.
    for (uint32_t k = 0; k < 300; ++k) {
        EXPECT_GT(planBlockEnd(k), k);
        if (k > 0 && planBlockEnd(k - 1) != k) {
            EXPECT_EQ(planBlockEnd(k), planBlockEnd(k - 1));
        }
    }
}

TEST(PhaseWire, APlanAndAPhaseComeBackAsTheyWent) {
    RoundPlan p;
    p.first = 17, p.count = 3, p.lightPaths = 123456789012ull, p.carried = {1, -4};
    const RoundPlan q = decodeRoundPlan(encodeRoundPlan(p));
    EXPECT_FALSE(q.stop);
    EXPECT_EQ(q.first, 17u);
    EXPECT_EQ(q.count, 3u);
    EXPECT_EQ(q.lightPaths, p.lightPaths);
    EXPECT_EQ(q.carried, p.carried);

    PhaseOutcome o;
    o.stats.rays = 99, o.stats.lightCost = 2.5, o.stats.imphotonsStored = true;
    o.timeS = 0.125;
    o.image.width = 2, o.image.height = 1;
    o.image.pixels = {Rgb(1.f, 2.f, 3.f), Rgb(-0.f, 1e30f, 4.f)};
    o.image.quarters = {1, 2, 3, 4, 5, 6, 7, 8};
    std::string bytes;
    encodePhaseOutcome(o, &bytes);
    PhaseOutcome b;
    b.image.bias = {9.f};  // what the message does not hold goes
    decodePhaseOutcome(bytes, &b);
    EXPECT_EQ(std::memcmp(&b.stats, &o.stats, sizeof o.stats), 0);
    EXPECT_EQ(b.timeS, 0.125);
    EXPECT_EQ(b.image.width, 2);
    EXPECT_EQ(b.image.height, 1);
    ASSERT_EQ(b.image.pixels.size(), 2u);
    EXPECT_EQ(b.image.pixels[1].g, 1e30f);
    EXPECT_TRUE(std::signbit(b.image.pixels[1].r));
    EXPECT_EQ(b.image.quarters, o.image.quarters);
    EXPECT_TRUE(b.image.bias.empty());
}

TEST(PhaseWire, ADamagedMessageIsRefused) {
    RoundPlan p;
    p.carried = {1};
    std::string bytes = encodeRoundPlan(p);
    EXPECT_THROW(decodeRoundPlan(bytes.substr(0, bytes.size() - 1)), std::logic_error);
    EXPECT_THROW(decodeRoundPlan(bytes + "x"), std::logic_error);
    // A vector length past the message's end.
    PhaseOutcome o;
    std::string ob;
    encodePhaseOutcome(o, &ob);
    ob[sizeof(PhaseStats) + sizeof(double) + 2 * sizeof(int)] = '\x7f';
    EXPECT_THROW(decodePhaseOutcome(ob, &o), std::logic_error);
}
