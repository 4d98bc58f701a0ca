#include "transport/hid_errors.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <string>

#include "transport/wide_string.h"

namespace radbake {
namespace {

using Kind = TransportError::Kind;

TEST(HidErrors, OpenFailures) {
  EXPECT_EQ(hid_failure_kind(HidOperation::open, EACCES, "Permission denied", true), Kind::permission);
  EXPECT_EQ(hid_failure_kind(HidOperation::open, EPERM, "", true), Kind::permission);
  EXPECT_EQ(hid_failure_kind(HidOperation::open, ENOENT, "", true), Kind::not_found);
  EXPECT_EQ(hid_failure_kind(HidOperation::open, ENODEV, "", true), Kind::not_found);
  EXPECT_EQ(hid_failure_kind(HidOperation::open, 0, "", false), Kind::not_found);  // node vanished
  EXPECT_EQ(hid_failure_kind(HidOperation::open, EBUSY, "", true), Kind::io);
}

TEST(HidErrors, ReadAndWriteFailuresAfterUnplugAreGone) {
  for (HidOperation op : {HidOperation::read, HidOperation::write}) {
    EXPECT_EQ(hid_failure_kind(op, EIO, "", true), Kind::gone);
    EXPECT_EQ(hid_failure_kind(op, ENODEV, "", true), Kind::gone);
    EXPECT_EQ(hid_failure_kind(op, EPIPE, "", true), Kind::gone);
    EXPECT_EQ(hid_failure_kind(op, 0, "", false), Kind::gone);
    // hidapi's hidraw backend, on a poll() hangup, with errno left at whatever it was.
    EXPECT_EQ(hid_failure_kind(op, 0, "hid_read_timeout: unexpected poll error (device disconnected)", true), Kind::gone);
    EXPECT_EQ(hid_failure_kind(op, EINVAL, "Invalid argument", true), Kind::io);
  }
}

TEST(HidErrors, MessagesNameTargetPathAndFix) {
  const TransportError denied = hid_failure(HidOperation::open, EACCES, "Failed to open", true, "hid:1209:0002", "/dev/hidraw3");
  EXPECT_EQ(denied.kind(), Kind::permission);
  const std::string message = denied.what();
  EXPECT_NE(message.find("hid:1209:0002: open /dev/hidraw3"), std::string::npos) << message;
  EXPECT_NE(message.find("60-radbake.rules"), std::string::npos) << message;
}

TEST(HidErrors, ProbeOpenReportsErrno) {
  EXPECT_EQ(probe_open_errno("/nonexistent/hidraw99"), ENOENT);
  EXPECT_EQ(probe_open_errno("/dev/null"), 0);
}

TEST(WideString, EncodesUtf8) {
  EXPECT_EQ(wide_to_utf8(nullptr), "");
  EXPECT_EQ(wide_to_utf8(L"AB12"), "AB12");
  EXPECT_EQ(wide_to_utf8(L"\u00e9\u20ac\U0001F600"), "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
  const wchar_t bad[] = {static_cast<wchar_t>(0xD800), 0};
  EXPECT_EQ(wide_to_utf8(bad), "\xEF\xBF\xBD");
}

}  // namespace
}  // namespace radbake
