#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lost/core/transform.hpp"

using namespace lost::core;

namespace {
// A known similarity and the Places it maps, to fit against.
struct KnownFrames {
  Similarity2 truth{1.07, deg_to_rad(-33.0), Vec2{4.5, -12.25}};
  std::vector<Vec2> sender_places{{0.0, 0.0}, {10.0, 5.0}, {-3.0, 8.0}, {6.0, -7.0}};
  std::vector<PlacePair> pairs(std::size_t n) const {
    std::vector<PlacePair> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back({sender_places[i], truth.apply(sender_places[i])});
    return out;
  }
  TrailLimits limits{};
};
}  // namespace

TEST(Similarity, ApplyThenInverseIsIdentity) {
  const Similarity2 s{0.9, 1.2, Vec2{3.0, -1.0}};
  const Vec2 p{7.5, -2.25};
  const Vec2 back = s.inverse().apply(s.apply(p));
  EXPECT_NEAR(back.x(), p.x(), 1e-12);
  EXPECT_NEAR(back.y(), p.y(), 1e-12);
}

TEST(Similarity, ComposedEqualsSequential) {
  const Similarity2 a{1.1, 0.3, Vec2{1.0, 2.0}}, b{0.95, -1.0, Vec2{-4.0, 0.5}};
  const Vec2 p{2.0, -3.0};
  const Vec2 seq = b.apply(a.apply(p)), comp = a.then(b).apply(p);
  EXPECT_NEAR(seq.x(), comp.x(), 1e-12);
  EXPECT_NEAR(seq.y(), comp.y(), 1e-12);
}

TEST(SimilarityFromPlaces, TwoPlacesRecoverRotationScaleTranslation) {
  KnownFrames f;
  auto fit = similarity_from_places(f.pairs(2), f.limits);
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_NEAR(fit->scale, f.truth.scale, 1e-9);
  EXPECT_NEAR(fit->rotation, f.truth.rotation, 1e-9);
  EXPECT_NEAR(fit->translation.x(), f.truth.translation.x(), 1e-9);
  EXPECT_NEAR(fit->translation.y(), f.truth.translation.y(), 1e-9);
}

TEST(SimilarityFromPlaces, TwoPlacesMapOneVectorOntoTheOther) {
  // gamma(A_beta B_beta) = A_alpha B_alpha, exactly, for any two non-degenerate pairs.
  const std::vector<PlacePair> pairs{{{1.0, 1.0}, {-2.0, 3.0}}, {{11.0, 1.0}, {-2.0, 13.5}}};
  auto fit = similarity_from_places(pairs, TrailLimits{});
  ASSERT_TRUE(fit);
  for (const auto& p : pairs) {
    EXPECT_NEAR(fit->apply(p.sender).x(), p.receiver.x(), 1e-9);
    EXPECT_NEAR(fit->apply(p.sender).y(), p.receiver.y(), 1e-9);
  }
  EXPECT_NEAR(fit->rotation, deg_to_rad(90.0), 1e-9);
  EXPECT_NEAR(fit->scale, 1.05, 1e-9);
}

TEST(SimilarityFromPlaces, OnePlaceIsTranslationOnly) {
  const std::vector<PlacePair> pairs{{{2.0, 3.0}, {-1.0, 7.0}}};
  auto fit = similarity_from_places(pairs, TrailLimits{});
  ASSERT_TRUE(fit);
  EXPECT_DOUBLE_EQ(fit->scale, 1.0);
  EXPECT_DOUBLE_EQ(fit->rotation, 0.0);
  EXPECT_DOUBLE_EQ(fit->translation.x(), -3.0);
  EXPECT_DOUBLE_EQ(fit->translation.y(), 4.0);
}

TEST(SimilarityFromPlaces, ManyExactPlacesRecoverTheTruth) {
  KnownFrames f;
  auto fit = similarity_from_places(f.pairs(4), f.limits);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->scale, f.truth.scale, 1e-9);
  EXPECT_NEAR(fit->rotation, f.truth.rotation, 1e-9);
  EXPECT_NEAR(fit->translation.x(), f.truth.translation.x(), 1e-9);
}

TEST(SimilarityFromPlaces, LeastSquaresBeatsAnyTwoPlacesUnderNoise) {
  // Many noisy Places: the fit over all of them is closer to the truth than the
  // exact fit through the first two, and its residual is the least-squares minimum.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> where(-20.0, 20.0);
  const Similarity2 truth{1.02, deg_to_rad(25.0), Vec2{-3.0, 9.0}};
  TrailLimits ungated;   // random pairs may be close: this test is about the fit, not the gates
  ungated.min_baseline_m = 0.0;
  ungated.max_abs_log_scale = 10.0;
  double err_all = 0.0, err_two = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<PlacePair> pairs;
    for (int i = 0; i < 12; ++i) {
      const Vec2 s{where(rng), where(rng)};
      pairs.push_back({s, truth.apply(s) + Vec2{noise(rng), noise(rng)}});
    }
    auto all = similarity_from_places(pairs, ungated);
    auto two = similarity_from_places(std::span(pairs).first(2), ungated);
    ASSERT_TRUE(all && two);
    err_all += std::abs(all->rotation - truth.rotation);
    err_two += std::abs(two->rotation - truth.rotation);
    // The residual at the fit is below the residual at small perturbations of it.
    auto residual = [&](const Similarity2& s) {
      double r = 0.0;
      for (const auto& p : pairs) r += (s.apply(p.sender) - p.receiver).squaredNorm();
      return r;
    };
    const double at_fit = residual(all.value());
    for (const Similarity2& nudged : {Similarity2{all->scale * 1.001, all->rotation, all->translation},
                                      Similarity2{all->scale, all->rotation + 1e-3, all->translation},
                                      Similarity2{all->scale, all->rotation, all->translation + Vec2{0.01, 0.0}}})
      EXPECT_LT(at_fit, residual(nudged));
  }
  EXPECT_LT(err_all, err_two);
}

TEST(SimilarityFromPlaces, DegeneratePlacesAreRejected) {
  const std::vector<PlacePair> pairs{{{0.0, 0.0}, {0.0, 0.0}}, {{0.5, 0.0}, {10.0, 0.0}}};
  auto fit = similarity_from_places(pairs, TrailLimits{});
  ASSERT_FALSE(fit);
  EXPECT_EQ(fit.error().code, TransformError::degenerate_places);
  EXPECT_NE(fit.error().message.find("baseline"), std::string::npos);
}

TEST(SimilarityFromPlaces, ImplausibleScaleIsRejected) {
  const std::vector<PlacePair> pairs{{{0.0, 0.0}, {0.0, 0.0}}, {{10.0, 0.0}, {13.0, 0.0}}};   // scale 1.3
  auto fit = similarity_from_places(pairs, TrailLimits{});
  ASSERT_FALSE(fit);
  EXPECT_EQ(fit.error().code, TransformError::implausible_scale);
  // Within the gate (|ln 1.15| = 0.14) it passes.
  const std::vector<PlacePair> ok{{{0.0, 0.0}, {0.0, 0.0}}, {{10.0, 0.0}, {11.5, 0.0}}};
  EXPECT_TRUE(similarity_from_places(ok, TrailLimits{}));
}

TEST(SimilarityFromPlaces, NoPairsIsAnError) {
  EXPECT_EQ(similarity_from_places({}, TrailLimits{}).error().code, TransformError::no_pairs);
}
