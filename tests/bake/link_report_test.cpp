// report.json's "link": the solve's share of the link's counters, and its projection over a
// board's USB from the bytes and the round trips.
#include "bake/link_report.h"

#include <gtest/gtest.h>

namespace radbake::bake {
namespace {

TEST(LinkProjection, IsTheBytesAtTheLinksRatePlusItsFramesPerRoundTrip) {
  // 1.2 MB both ways and 1,000 requests: 1 s of bulk bandwidth and 1 ms a round trip; HID 18.75 s
  // of 64 KB/s and two frames a round trip.
  const LinkProjection p = project_link(1'200'000, 1'000);
  EXPECT_DOUBLE_EQ(p.usb_bulk_seconds, 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(p.hid_seconds, 18.75 + 2.0);
  EXPECT_DOUBLE_EQ(project_link(0, 0).hid_seconds, 0.0);
}

TEST(LinkReport, IsTheDifferenceOfTheCountersWithItsProjection) {
  LinkStats before, after;
  before.bytes_sent = 100;
  before.requests = 2;
  before.round_trips = 2;
  before.seconds = 0.5;
  after.bytes_sent = 64'100;
  after.bytes_received = 32'000;
  after.requests = 12;
  after.round_trips = 12;
  after.seconds = 2.0;
  const LinkReport r = link_report(before, after);
  EXPECT_EQ(r.bytes_sent, 64'000u);
  EXPECT_EQ(r.requests, 10u);
  EXPECT_DOUBLE_EQ(r.round_trips, 10.0);
  EXPECT_DOUBLE_EQ(r.seconds, 1.5);
  EXPECT_DOUBLE_EQ(r.projected.hid_seconds, 96'000 / 64e3 + 10 * 2e-3);
  EXPECT_DOUBLE_EQ(r.projected.usb_bulk_seconds, 96'000 / 1.2e6 + 10 * 1e-3);
  const nlohmann::json j = r;
  EXPECT_DOUBLE_EQ(j.at("projected").at("hid_seconds").get<double>(), r.projected.hid_seconds);
  EXPECT_EQ(j.get<LinkReport>().requests, 10u);
  EXPECT_DOUBLE_EQ(j.get<LinkReport>().round_trips, 10.0);
}

TEST(LinkReport, AWindowedSolveIsProjectedWithTheRoundTripsItPaidNotOnePerRequest) {
  // 1,000 requests sent eight in flight: 125 round trips, so 0.125 s of HID frames, not 2 s.
  LinkStats before, after;
  after.bytes_sent = 64'000;
  after.requests = 1'000;
  after.round_trips = 125;
  after.window = 8;
  after.most_in_flight = 8;
  const LinkReport r = link_report(before, after);
  EXPECT_DOUBLE_EQ(r.projected.hid_seconds, 64'000 / 64e3 + 125 * 2e-3);
  EXPECT_DOUBLE_EQ(r.projected.usb_bulk_seconds, 64'000 / 1.2e6 + 125 * 1e-3);
}

}  // namespace
}  // namespace radbake::bake
