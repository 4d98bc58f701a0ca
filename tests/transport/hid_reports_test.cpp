#include "transport/hid_reports.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "transport/pending_bytes.h"

namespace radbake {
namespace {

std::vector<std::uint8_t> pattern(std::size_t length) {
  std::vector<std::uint8_t> bytes(length);
  for (std::size_t i = 0; i < length; ++i) bytes[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return bytes;
}

// The framing itself is tested with the shared code (tests/protocol/hid_report_test.cpp); these
// test the host's splitting and joining of whole streams.
TEST(HidReports, LayoutIsLengthByteThenPayload) {
  const auto reports = split_into_reports(std::vector<std::uint8_t>{0xAA, 0xBB, 0xCC});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0][0], 3);
  EXPECT_EQ(reports[0][1], 0xAA);
  EXPECT_EQ(reports[0][2], 0xBB);
  EXPECT_EQ(reports[0][3], 0xCC);
  for (std::size_t i = 4; i < protocol::kHidReportBytes; ++i) EXPECT_EQ(reports[0][i], 0) << "padding at " << i;
}

class HidRoundTrip : public testing::TestWithParam<std::size_t> {};

TEST_P(HidRoundTrip, SplitsIntoCeilLengthOver63ReportsAndJoinsBack) {
  const std::size_t length = GetParam();
  const auto stream = pattern(length);
  const auto reports = split_into_reports(stream);
  const std::size_t expected_reports = (length + 62) / 63;
  EXPECT_EQ(reports.size(), expected_reports);
  EXPECT_EQ(protocol::hid_report_count(length), expected_reports);
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const std::size_t expected_payload = r + 1 < reports.size() ? 63 : length - 63 * r;
    EXPECT_EQ(reports[r][0], expected_payload) << "report " << r;
  }
  const JoinedStream joined = join_reports(reports);
  EXPECT_EQ(joined.bytes, stream);
  EXPECT_EQ(joined.empty_reports, 0u);
  EXPECT_EQ(joined.malformed_reports, 0u);
}

INSTANTIATE_TEST_SUITE_P(Lengths, HidRoundTrip, testing::Values(0, 1, 62, 63, 64, 126, 127, 1000));

TEST(HidReports, JoinSkipsEmptyReportsAndCountsThem) {
  HidReport empty{};
  const auto data = split_into_reports(pattern(70));
  const std::vector<HidReport> reports{empty, data[0], empty, empty, data[1]};
  const JoinedStream joined = join_reports(reports);
  EXPECT_EQ(joined.bytes, pattern(70));
  EXPECT_EQ(joined.empty_reports, 3u);
  EXPECT_EQ(joined.malformed_reports, 0u);
}

TEST(HidReports, JoinRefusesLengthOver63AndCountsIt) {
  auto reports = split_into_reports(pattern(130));  // 63 + 63 + 4
  reports[1][0] = 64;                               // claims more than a report holds
  HidReport worst{};
  worst[0] = 0xFF;
  reports.push_back(worst);
  const JoinedStream joined = join_reports(reports);
  auto expected = pattern(130);
  expected.erase(expected.begin() + 63, expected.begin() + 126);  // the refused report's bytes
  EXPECT_EQ(joined.bytes, expected);
  EXPECT_EQ(joined.malformed_reports, 2u);
  EXPECT_EQ(joined.empty_reports, 0u);
}

TEST(HidReports, AppendDropsATruncatedReportAndKeepsTheNext) {
  JoinedStream joined;
  append_report(joined, std::vector<std::uint8_t>{5, 1, 2});
  append_report(joined, std::vector<std::uint8_t>{1, 9});
  EXPECT_EQ(joined.bytes, (std::vector<std::uint8_t>{9}));
  EXPECT_EQ(joined.malformed_reports, 1u);
}

TEST(PendingBytes, KeepsWhatDidNotFitForTheNextRead) {
  PendingBytes pending;
  const auto payload = pattern(63);
  std::vector<std::uint8_t> out(20);
  EXPECT_EQ(pending.deliver(payload, out), 20u);
  EXPECT_EQ(pending.size(), 43u);
  std::vector<std::uint8_t> received(out);
  while (!pending.empty()) {
    const std::size_t n = pending.take(out);
    ASSERT_GT(n, 0u);
    received.insert(received.end(), out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
  }
  EXPECT_EQ(received, payload);
  EXPECT_EQ(pending.take(out), 0u);
}

}  // namespace
}  // namespace radbake
