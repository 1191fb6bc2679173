// The one-contact-per-surface rule on the configurations it must tell apart: a flat surface (one
// contact), a convex edge or vertex (one), a concave corner (one per side), chains of pieces across
// a large sphere's footprint (resolved to the kept one), and candidates that do not touch.
#include "rubble/engine/contact/surface_contact_rule.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace rubble;

namespace {
/// shares[k][j]: the closest point of candidate k lies on piece j.
std::vector<int> apply(const std::vector<SurfaceTouch>& touch, const std::vector<std::vector<bool>>& shares) {
    std::vector<int> kept_by(touch.size(), 99);
    applySurfaceContactRule(std::span<const SurfaceTouch>(touch), std::span<int>(kept_by),
                            [&](std::size_t k, std::size_t j) { return bool(shares[k][j]); });
    return kept_by;
}
}  // namespace

TEST(SurfaceContactRule, FlatSurfaceKeepsThePieceUnderTheCentre) {
    // A: the foot of the perpendicular; B: its closest point is on the edge it shares with A.
    const auto kept = apply({{0.009, true, false}, {0.0095, true, true}}, {{false, false}, {true, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, 0}));
}

TEST(SurfaceContactRule, ConvexEdgeKeepsOneOfTheTwoEqualContacts) {
    // Both faces' closest point is the edge itself: the same distance, each on the other piece.
    const auto kept = apply({{0.008, true, true}, {0.008, true, true}}, {{false, true}, {true, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, 0}));
}

TEST(SurfaceContactRule, ConcaveCornerKeepsBothSides) {
    const auto kept = apply({{0.008, true, false}, {0.009, true, false}}, {{false, true}, {true, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, kKept}));
}

TEST(SurfaceContactRule, ChainsAcrossALargeFootprintEndAtTheKeptPiece) {
    // C's closest point is on B (not on A), B's on A: both lean on A in the end.
    const auto kept = apply({{0.02, true, true}, {0.01, true, false}, {0.015, true, true}},
                            {{false, false, true}, {false, false, false}, {false, true, false}});
    EXPECT_EQ(kept, (std::vector<int>{1, kKept, 1}));
}

TEST(SurfaceContactRule, OnlyTouchingNearerPiecesCount) {
    // The piece that would carry B does not touch: B stays. A far piece is never dropped nor used.
    auto kept = apply({{0.02, false, false}, {0.0095, true, true}}, {{false, false}, {true, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, kKept}));
    // A nearer-looking candidate later in the list still leads: order is by distance, then index.
    kept = apply({{0.0095, true, true}, {0.009, true, false}}, {{false, true}, {false, false}});
    EXPECT_EQ(kept, (std::vector<int>{1, kKept}));
}

namespace {
/// The rule with both tests: shares[k][j] and smooth[k][j].
std::vector<int> applySmooth(const std::vector<SurfaceTouch>& touch, const std::vector<std::vector<bool>>& shares,
                             const std::vector<std::vector<bool>>& smooth) {
    std::vector<int> kept_by(touch.size(), 99);
    applySurfaceContactRule(
        std::span<const SurfaceTouch>(touch), std::span<int>(kept_by), [&](std::size_t k, std::size_t j) { return bool(shares[k][j]); },
        [&](std::size_t k, std::size_t j) { return bool(smooth[k][j]); });
    return kept_by;
}
}  // namespace

TEST(SurfaceContactRule, ShallowDimpleKeepsOnlyTheNearerFace) {
    // Two faces of a dimple, both with the foot inside: one smooth surface, so one push.
    const auto kept = applySmooth({{0.009, true, false}, {0.0095, true, false}}, {{false, true}, {true, false}},
                                  {{false, true}, {true, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, 0}));
}

TEST(SurfaceContactRule, DimpleChainsEndAtTheNearestFaceAndCornersStayApart) {
    // A and B are one smooth dimple (B leans on A); C is across a real corner from both (kept);
    // D's closest point is on B's edge (leans on B, so on A).
    const auto kept = applySmooth({{0.008, true, false}, {0.009, true, false}, {0.0085, true, false}, {0.0095, true, true}},
                                  {{false, false, false, false}, {false, false, false, false}, {false, false, false, false},
                                   {false, true, false, false}},
                                  {{false, true, false, false}, {true, false, false, false}, {false, false, false, false},
                                   {false, false, false, false}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, 0, kKept, 0}));
}

TEST(SurfaceContactRule, SmoothnessIsNotAskedOfPiecesTouchedOnTheirOutline) {
    // B's closest point is on its outline but not on A: kept, however smooth the two are.
    const auto kept = applySmooth({{0.009, true, false}, {0.0095, true, true}}, {{false, false}, {false, false}},
                                  {{true, true}, {true, true}});
    EXPECT_EQ(kept, (std::vector<int>{kKept, kKept}));
}
