#include "radbake/protocol/hid_report.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace radbake::protocol {
namespace {

using Report = std::array<std::uint8_t, kHidReportBytes>;

TEST(HidReport, IsALengthByteThen63StreamBytes) {
  EXPECT_EQ(kHidReportBytes, 64u);
  EXPECT_EQ(kHidReportStreamOffset, 1u);
  EXPECT_EQ(kHidReportPayloadMax, 63u);
}

TEST(HidReport, CountsCeilStreamBytesOver63) {
  EXPECT_EQ(hid_report_count(0), 0u);
  EXPECT_EQ(hid_report_count(1), 1u);
  EXPECT_EQ(hid_report_count(63), 1u);
  EXPECT_EQ(hid_report_count(64), 2u);
  EXPECT_EQ(hid_report_count(126), 2u);
  EXPECT_EQ(hid_report_count(127), 3u);
  EXPECT_EQ(hid_report_count(1000), 16u);
}

TEST(HidReport, EncodeTakesAtMost63BytesAndZeroesTheRest) {
  std::vector<std::uint8_t> stream(100);
  for (std::size_t i = 0; i < stream.size(); ++i) stream[i] = static_cast<std::uint8_t>(i + 1);
  Report report;
  report.fill(0xEE);
  EXPECT_EQ(encode_hid_report(stream.data(), stream.size(), report.data()), 63u);
  EXPECT_EQ(report[0], 63);
  for (std::size_t i = 0; i < 63; ++i) EXPECT_EQ(report[1 + i], stream[i]) << i;

  report.fill(0xEE);
  EXPECT_EQ(encode_hid_report(stream.data(), 3, report.data()), 3u);
  EXPECT_EQ(report[0], 3);
  EXPECT_EQ(report[3], 3);
  for (std::size_t i = 4; i < kHidReportBytes; ++i) EXPECT_EQ(report[i], 0) << "padding at " << i;

  report.fill(0xEE);
  EXPECT_EQ(encode_hid_report(stream.data(), 0, report.data()), 0u);
  EXPECT_EQ(report, Report{}) << "no bytes: an empty report";
}

TEST(HidReport, FinishFramesBytesAlreadyInPlace) {
  Report report;
  report.fill(0xEE);
  report[1] = 0xAA;
  report[2] = 0xBB;
  finish_hid_report(report.data(), 2);
  EXPECT_EQ(report[0], 2);
  EXPECT_EQ(report[1], 0xAA);
  EXPECT_EQ(report[2], 0xBB);
  for (std::size_t i = 3; i < kHidReportBytes; ++i) EXPECT_EQ(report[i], 0) << "padding at " << i;
}

HidReportStatus status_of(std::vector<std::uint8_t> report) { return decode_hid_report(report.data(), report.size()).status; }

TEST(HidReport, DecodeClassifiesEachShape) {
  const std::vector<std::uint8_t> ok{2, 0x10, 0x20, 0, 0};
  const HidReportView view = decode_hid_report(ok.data(), ok.size());
  EXPECT_EQ(view.status, HidReportStatus::payload);
  ASSERT_EQ(view.length, 2u);
  EXPECT_EQ(view.payload, ok.data() + 1) << "the stream bytes are read in place";

  EXPECT_EQ(status_of({0, 1, 2}), HidReportStatus::empty);
  EXPECT_EQ(status_of({64}), HidReportStatus::bad_length);
  EXPECT_EQ(status_of({0xFF}), HidReportStatus::bad_length);
  // Arrived shorter than its length byte says (a short read): its bytes cannot be trusted.
  EXPECT_EQ(status_of({5, 1, 2}), HidReportStatus::truncated);
  EXPECT_EQ(decode_hid_report(nullptr, 0).status, HidReportStatus::truncated);
  const std::vector<std::uint8_t> bad{64};
  EXPECT_EQ(decode_hid_report(bad.data(), bad.size()).length, 0u);
}

TEST(HidReport, DecodeReadsBackWhatEncodeWrote) {
  for (std::size_t length : {1u, 2u, 62u, 63u}) {
    std::vector<std::uint8_t> stream(length, 0x5A);
    Report report;
    encode_hid_report(stream.data(), stream.size(), report.data());
    const HidReportView view = decode_hid_report(report.data(), report.size());
    ASSERT_EQ(view.status, HidReportStatus::payload) << length;
    EXPECT_EQ(std::vector<std::uint8_t>(view.payload, view.payload + view.length), stream) << length;
  }
}

}  // namespace
}  // namespace radbake::protocol
