#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lost/core/merge.hpp"

using namespace lost::core;

namespace {
// Two robots whose frames differ by a known similarity. The sender holds the
// paper's example trail: A at (0,0), B at (10,5), a crumb [A, (3,4), 20, 201].
struct TwoFrames {
  EventSet events{{"A", "B", "C"}};
  Similarity2 sender_to_receiver{1.04, deg_to_rad(37.0), Vec2{-6.0, 2.5}};
  TrailLimits limits{};
  Trail receiver{1.5, 240.0, 1000};

  TrailPacket paper_trail() const {
    TrailPacket p;
    p.robot = "sender";
    p.places = {{"A", {0.0, 0.0}}, {"B", {10.0, 5.0}}};
    p.crumbs = {{"A", {3.0, 4.0}, 20.0, 201.0}};
    return p;
  }
  // The receiver experienced A and B at the true images of the sender's Places.
  void receiver_knows(std::initializer_list<const char*> names) {
    const TrailPacket p = paper_trail();
    for (const char* n : names)
      for (const auto& place : p.places)
        if (place.event == n) receiver.experience(*events.find(n), sender_to_receiver.apply(place.location), 0.0);
  }
  CheckedTrail checked(const TrailPacket& p) const {
    auto c = check_packet(p, events, limits);
    EXPECT_TRUE(c);
    return c.value();
  }
  std::vector<Crumb> crumbs() const {
    std::vector<Crumb> out;
    receiver.for_each_crumb([&](const Crumb& c) { out.push_back(c); });
    return out;
  }
};
}  // namespace

TEST(MergeTrail, PaperExampleCarriedThroughKnownTransformAndBack) {
  TwoFrames f;
  f.receiver_knows({"A", "B"});
  auto result = merge_trail(f.receiver, f.checked(f.paper_trail()), MergePolicy::optimistic, f.limits, 300.0);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->common_places, 2u);
  const auto crumbs = f.crumbs();
  ASSERT_EQ(crumbs.size(), 1u);
  const Vec2 expected = f.sender_to_receiver.apply({3.0, 4.0});
  // The Trail keeps a location to half its location_step() (trail.hpp).
  const double kept = 0.5 * f.receiver.location_step() + 1e-12;
  EXPECT_NEAR(crumbs[0].location.x(), expected.x(), kept);
  EXPECT_NEAR(crumbs[0].location.y(), expected.y(), kept);
  EXPECT_DOUBLE_EQ(crumbs[0].d, 20.0);
  EXPECT_DOUBLE_EQ(crumbs[0].t_created, 0.0);   // the sender's clock (201 s) is not kept for a team-mate's crumb
  EXPECT_DOUBLE_EQ(crumbs[0].t_received, 300.0);
  // And back: the inverse transform returns the crumb to (3, 4) in the sender's frame.
  const Vec2 back = result->transform.inverse().apply(crumbs[0].location);
  const double kept_back = kept / result->transform.scale;
  EXPECT_NEAR(back.x(), 3.0, kept_back);
  EXPECT_NEAR(back.y(), 4.0, kept_back);
}

TEST(MergeTrail, PoliciesSideBySide) {
  // Receiver knows only A (one common Place), then nothing (no common Place).
  for (const bool knows_a : {true, false}) {
    for (const MergePolicy policy : {MergePolicy::optimistic, MergePolicy::pessimistic, MergePolicy::none}) {
      TwoFrames f;
      if (knows_a) f.receiver_knows({"A"});
      auto result = merge_trail(f.receiver, f.checked(f.paper_trail()), policy, f.limits, 1.0);
      SCOPED_TRACE(std::string(to_string(policy)) + (knows_a ? " one common" : " none common"));
      if (policy == MergePolicy::pessimistic) {
        ASSERT_FALSE(result);
        EXPECT_EQ(result.error().code, Reject::too_few_common_places);
        EXPECT_EQ(f.receiver.crumb_count(), 0u);
        continue;
      }
      ASSERT_TRUE(result);
      const Vec2 got = f.crumbs().at(0).location;
      Vec2 want{3.0, 4.0};   // none, or optimistic with nothing common: copied as-is
      if (policy == MergePolicy::optimistic && knows_a) want += f.sender_to_receiver.apply({0.0, 0.0});   // translation only
      EXPECT_NEAR(got.x(), want.x(), 0.5 * f.receiver.location_step() + 1e-12);
      EXPECT_NEAR(got.y(), want.y(), 0.5 * f.receiver.location_step() + 1e-12);
    }
  }
  // With two common Places, none still copies as-is while the others transform.
  for (const MergePolicy policy : {MergePolicy::optimistic, MergePolicy::pessimistic, MergePolicy::none}) {
    TwoFrames f;
    f.receiver_knows({"A", "B"});
    ASSERT_TRUE(merge_trail(f.receiver, f.checked(f.paper_trail()), policy, f.limits, 1.0));
    const Vec2 want = policy == MergePolicy::none ? Vec2{3.0, 4.0} : f.sender_to_receiver.apply({3.0, 4.0});
    EXPECT_NEAR(f.crumbs().at(0).location.x(), want.x(), 0.5 * f.receiver.location_step() + 1e-12);
  }
}

TEST(MergeTrail, SendersPlacesFitTheTransformButAreNeverAdopted) {
  TwoFrames f;
  f.receiver_knows({"A"});
  TrailPacket p = f.paper_trail();
  p.places.push_back({"C", {-4.0, 6.0}});
  ASSERT_TRUE(merge_trail(f.receiver, f.checked(p), MergePolicy::optimistic, f.limits, 1.0));
  EXPECT_EQ(f.receiver.places().size(), 1u);           // only its own A
  EXPECT_EQ(f.receiver.place(*f.events.find("B")), nullptr);
  EXPECT_EQ(f.receiver.place(*f.events.find("C")), nullptr);
}

TEST(MergeTrail, ThreeCommonPlacesUseTheLeastSquaresFit) {
  TwoFrames f;
  TrailPacket p = f.paper_trail();
  p.places.push_back({"C", {-4.0, 6.0}});
  for (const auto& place : p.places)   // receiver's Places are the truth plus a little error
    f.receiver.experience(*f.events.find(place.event),
                          f.sender_to_receiver.apply(place.location) + Vec2{0.03, -0.02}, 0.0);
  auto result = merge_trail(f.receiver, f.checked(p), MergePolicy::optimistic, f.limits, 1.0);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->common_places, 3u);
  EXPECT_NEAR(result->transform.rotation, f.sender_to_receiver.rotation, 1e-3);
  EXPECT_NEAR(result->transform.scale, f.sender_to_receiver.scale, 1e-3);
}

// Each hostile input is rejected with its reason and leaves the receiver's Trail as it was.
struct BadInput {
  const char* name;
  Reject reason;
  void (*spoil)(TrailPacket&);
};

class MergeRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(MergeRejects, WithReasonAndTrailUnchanged) {
  TwoFrames f;
  f.receiver_knows({"A", "B"});
  f.receiver.add_crumb(Crumb{0, {1.0, 1.0}, 3.0, 0.0, 0.0});
  TrailPacket p = f.paper_trail();
  GetParam().spoil(p);
  auto checked = check_packet(p, f.events, f.limits);
  Reject got;
  if (!checked) {
    got = checked.error().code;
  } else {
    auto merged = merge_trail(f.receiver, checked.value(), MergePolicy::optimistic, f.limits, 1.0);
    ASSERT_FALSE(merged) << "accepted a hostile trail";
    got = merged.error().code;
  }
  EXPECT_EQ(got, GetParam().reason) << to_string(got);
  EXPECT_EQ(f.receiver.crumb_count(), 1u);
  EXPECT_EQ(f.receiver.places().size(), 2u);
  EXPECT_EQ(f.receiver.place(0)->location, f.sender_to_receiver.apply({0.0, 0.0}));
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    EveryReason, MergeRejects,
    ::testing::Values(
        BadInput{"empty_sender", Reject::bad_sender, [](TrailPacket& p) { p.robot.clear(); }},
        BadInput{"long_sender", Reject::bad_sender, [](TrailPacket& p) { p.robot = std::string(33, 'x'); }},
        BadInput{"nan_crumb", Reject::non_finite, [](TrailPacket& p) { p.crumbs[0].location.x() = kNaN; }},
        BadInput{"inf_place", Reject::non_finite, [](TrailPacket& p) { p.places[1].location.y() = kInf; }},
        BadInput{"nan_d", Reject::non_finite, [](TrailPacket& p) { p.crumbs[0].d = kNaN; }},
        BadInput{"inf_t", Reject::non_finite, [](TrailPacket& p) { p.crumbs[0].t = -kInf; }},
        BadInput{"negative_d", Reject::negative_distance, [](TrailPacket& p) { p.crumbs[0].d = -1.0; }},
        BadInput{"huge_coordinate", Reject::out_of_range, [](TrailPacket& p) { p.crumbs[0].location.x() = 1e12; }},
        BadInput{"huge_d", Reject::out_of_range, [](TrailPacket& p) { p.crumbs[0].d = 1e300; }},   // a float's inf in a Trail
        BadInput{"unknown_crumb_event", Reject::unknown_event, [](TrailPacket& p) { p.crumbs[0].event = "Z"; }},
        BadInput{"unknown_place_event", Reject::unknown_event, [](TrailPacket& p) { p.places[0].event = "Z"; }},
        BadInput{"duplicate_place", Reject::duplicate_place, [](TrailPacket& p) { p.places.push_back(p.places[0]); }},
        BadInput{"too_many_places", Reject::too_many_places,
                 [](TrailPacket& p) { p.places.resize(17, NamedPlace{"A", {0.0, 0.0}}); }},
        BadInput{"too_many_crumbs", Reject::too_many_crumbs,
                 [](TrailPacket& p) { p.crumbs.resize(17, p.crumbs[0]); }},
        BadInput{"degenerate_places", Reject::degenerate_places,
                 [](TrailPacket& p) { p.places[1].location = {0.5, 0.2}; }},
        BadInput{"implausible_scale", Reject::implausible_scale,
                 [](TrailPacket& p) { p.places[1].location = {20.0, 10.0}; }}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

// A receiver that knows one Place fits a translation on it alone; a sender
// whose two Places coincide would then place its other Event (and a crumb of
// small d for it) wherever it likes.
TEST(CheckPacket, RefusesCoincidingPlacesEvenWhenOnlyOneIsCommon) {
  TwoFrames f;
  f.receiver_knows({"A"});
  TrailPacket p = f.paper_trail();
  p.places[1].location = p.places[0].location + Vec2{0.3, 0.0};
  auto checked = check_packet(p, f.events, f.limits);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().code, Reject::degenerate_places);
  p.places[1].location = p.places[0].location + Vec2{0.6, 0.0};   // half a metre apart is still experience
  EXPECT_TRUE(check_packet(p, f.events, f.limits));
}

TEST(CheckPacket, RejectsOversizeBeforeReadingContents) {
  TwoFrames f;
  TrailPacket p = f.paper_trail();
  p.crumbs.resize(10'000, NamedCrumb{"A", {kNaN, 0.0}, 0.0, 0.0});
  EXPECT_EQ(check_packet(p, f.events, f.limits).error().code, Reject::too_many_crumbs);
}
