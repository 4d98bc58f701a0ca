#include "transport/usb_errors.h"

#include <gtest/gtest.h>
#include <libusb.h>

#include <string>

namespace radbake {
namespace {

using Kind = TransportError::Kind;

TEST(UsbErrors, MapsEveryLibusbCode) {
  EXPECT_EQ(usb_error_kind(LIBUSB_ERROR_NO_DEVICE), Kind::gone);
  EXPECT_EQ(usb_error_kind(LIBUSB_ERROR_ACCESS), Kind::permission);
  EXPECT_EQ(usb_error_kind(LIBUSB_ERROR_NOT_FOUND), Kind::not_found);
  for (int code :
       {LIBUSB_ERROR_IO, LIBUSB_ERROR_INVALID_PARAM, LIBUSB_ERROR_BUSY, LIBUSB_ERROR_TIMEOUT, LIBUSB_ERROR_OVERFLOW,
        LIBUSB_ERROR_PIPE, LIBUSB_ERROR_INTERRUPTED, LIBUSB_ERROR_NO_MEM, LIBUSB_ERROR_NOT_SUPPORTED, LIBUSB_ERROR_OTHER}) {
    EXPECT_EQ(usb_error_kind(code), Kind::io) << libusb_error_name(code);
  }
  EXPECT_EQ(usb_error_kind(-1234), Kind::io);  // a code from a newer libusb
}

TEST(UsbErrors, PermissionMessageNamesTheUdevRule) {
  const TransportError e = usb_error(LIBUSB_ERROR_ACCESS, "usb:1209:0002", "open 1209:0002");
  EXPECT_EQ(e.kind(), Kind::permission);
  const std::string message = e.what();
  EXPECT_NE(message.find("usb:1209:0002: open 1209:0002: LIBUSB_ERROR_ACCESS"), std::string::npos) << message;
  EXPECT_NE(message.find("boards/udev/60-radbake.rules"), std::string::npos) << message;
}

TEST(UsbErrors, GoneAndBusyMessagesSayWhatHappened) {
  const TransportError gone = usb_error(LIBUSB_ERROR_NO_DEVICE, "usb:1209:0002:AB", "bulk IN");
  EXPECT_EQ(gone.kind(), Kind::gone);
  EXPECT_NE(std::string(gone.what()).find("unplugged"), std::string::npos) << gone.what();
  const TransportError busy = usb_error(LIBUSB_ERROR_BUSY, "usb:1209:0002", "claim interface 0");
  EXPECT_EQ(busy.kind(), Kind::io);
  EXPECT_NE(std::string(busy.what()).find("LIBUSB_ERROR_BUSY"), std::string::npos) << busy.what();
  EXPECT_NE(std::string(busy.what()).find("claimed"), std::string::npos) << busy.what();
}

}  // namespace
}  // namespace radbake
