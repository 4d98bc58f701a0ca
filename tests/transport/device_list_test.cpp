#include "transport/device_list.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "transport/hid_transport.h"
#include "transport/usb_context.h"
#include "transport/usb_transport.h"

namespace radbake {
namespace {

namespace fs = std::filesystem;

TEST(DeviceList, LibusbStarts) {
  EXPECT_NO_THROW({
    const UsbContext context;
    EXPECT_NE(context.get(), nullptr);
  });
}

TEST(DeviceList, ListsWithoutThrowingWhateverIsAttached) {
  DeviceListing listing;
  ASSERT_NO_THROW(listing = list_devices());
  for (const DeviceCandidate& d : listing.devices) {
    EXPECT_EQ((UsbId{d.vid, d.pid}), radbake_usb_id) << d.path;
    EXPECT_FALSE(d.path.empty());
    EXPECT_FALSE(d.target.empty());
    EXPECT_EQ(d.openable, d.problem.empty()) << d.path << ": " << d.problem;
  }
  for (const std::string& warning : listing.warnings) std::cout << "warning: " << warning << "\n";
}

TEST(DeviceList, AnIdNoDeviceHasGivesAnEmptyList) {
  DeviceListOptions options;
  options.ids = {UsbId{0xFFFF, 0xFFFE}};
  const DeviceListing listing = list_devices(options);
  EXPECT_TRUE(listing.devices.empty());
}

TEST(DeviceList, MissingSysfsIsAWarningNotAnError) {
  DeviceListOptions options;
  options.usb = false;
  options.hid = false;
  options.sysfs_root = "/nonexistent/sys";
  const DeviceListing listing = list_devices(options);
  EXPECT_TRUE(listing.devices.empty());
  ASSERT_EQ(listing.warnings.size(), 1u);
  EXPECT_NE(listing.warnings[0].find("/nonexistent/sys/class/tty"), std::string::npos) << listing.warnings[0];
}

// A fake sysfs tree shaped like the kernel's: /sys/class/tty/NAME/device links into the USB
// device's interface directory, whose parent holds idVendor, idProduct, serial, product.
class FakeSysfs : public testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/radbake-sysfs-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    root_ = pattern;
    fs::create_directories(root_ / "sys/class/tty");
    fs::create_directories(root_ / "dev");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text << "\n"; }

  // `levels` directories between the tty's device link and the USB device (1 for cdc-acm's
  // interface, 2 for usb-serial's port under the interface).
  void add_usb_tty(const std::string& name, const std::string& usb_dir, const std::string& vid, const std::string& pid,
                   const std::string& serial, int levels) {
    const fs::path device = root_ / "sys/devices/pci0000:00/usb1" / usb_dir;
    fs::path leaf = device / (usb_dir + ":1.0");
    if (levels == 2) leaf /= "ttyUSB0";
    fs::create_directories(leaf);
    write(device / "idVendor", vid);
    write(device / "idProduct", pid);
    write(device / "serial", serial);
    write(device / "product", "radbake board");
    write(device / "manufacturer", "radbake");
    const fs::path entry = root_ / "sys/class/tty" / name;
    fs::create_directories(entry);
    fs::create_directory_symlink(leaf, entry / "device");
    write(root_ / "dev" / name, "");
  }

  DeviceListOptions options() const {
    DeviceListOptions o;
    o.usb = false;
    o.hid = false;
    o.sysfs_root = root_ / "sys";
    o.dev_root = root_ / "dev";
    return o;
  }

  fs::path root_;
};

TEST_F(FakeSysfs, FindsTtysOfTheProjectIdOnly) {
  add_usb_tty("ttyACM0", "1-1", "1209", "0002", "AB12", 1);
  add_usb_tty("ttyUSB0", "1-2", "1209", "0002", "CD34", 2);
  add_usb_tty("ttyACM1", "1-3", "2e8a", "000a", "PICO", 1);  // someone else's board
  fs::create_directories(root_ / "sys/class/tty/tty1");      // a virtual tty: no device link

  const DeviceListing listing = list_devices(options());
  EXPECT_TRUE(listing.warnings.empty());
  ASSERT_EQ(listing.devices.size(), 2u);
  const DeviceCandidate& acm = listing.devices[0];
  EXPECT_EQ(acm.transport, DeviceTransport::serial);
  EXPECT_EQ(transport_name(acm.transport), "serial");
  EXPECT_EQ(acm.vid, 0x1209);
  EXPECT_EQ(acm.pid, 0x0002);
  EXPECT_EQ(acm.serial, "AB12");
  EXPECT_EQ(acm.product, "radbake board");
  EXPECT_EQ(acm.manufacturer, "radbake");
  EXPECT_EQ(acm.path, (root_ / "dev/ttyACM0").string());
  EXPECT_EQ(acm.target, "serial:" + (root_ / "dev/ttyACM0").string());
  EXPECT_TRUE(acm.openable);
  EXPECT_TRUE(acm.problem.empty());
  EXPECT_EQ(listing.devices[1].serial, "CD34");
  EXPECT_EQ(listing.devices[1].path, (root_ / "dev/ttyUSB0").string());
}

TEST_F(FakeSysfs, MissingDeviceNodeIsNotOpenableAndSaysWhy) {
  add_usb_tty("ttyACM5", "1-1", "1209", "0002", "AB12", 1);
  fs::remove(root_ / "dev/ttyACM5");
  const DeviceListing listing = list_devices(options());
  ASSERT_EQ(listing.devices.size(), 1u);
  EXPECT_FALSE(listing.devices[0].openable);
  EXPECT_NE(listing.devices[0].problem.find("ttyACM5"), std::string::npos) << listing.devices[0].problem;
}

TEST_F(FakeSysfs, OtherIdsCanBeAskedFor) {
  add_usb_tty("ttyACM1", "1-3", "2e8a", "000a", "PICO", 1);
  DeviceListOptions o = options();
  o.ids = {UsbId{0x2e8a, 0x000a}};
  const DeviceListing listing = list_devices(o);
  ASSERT_EQ(listing.devices.size(), 1u);
  EXPECT_EQ(listing.devices[0].serial, "PICO");
}

// Opening a USB or HID target with nothing of that ID attached says not_found, not a crash or
// a hang. (An ID no real device uses, so a board on a developer's desk does not change this.)
TEST(DeviceAbsent, UsbTargetIsNotFound) {
  try {
    UsbTransport transport(UsbTarget{{0xFFFF, 0xFFFE}, std::nullopt});
    FAIL() << "opened a device that is not there";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), TransportError::Kind::not_found) << e.what();
    EXPECT_NE(std::string(e.what()).find("ffff:fffe"), std::string::npos) << e.what();
  }
}

TEST(DeviceAbsent, HidTargetIsNotFound) {
  try {
    HidTransport transport(HidTarget{{0xFFFF, 0xFFFE}, "X1"});
    FAIL() << "opened a device that is not there";
  } catch (const TransportError& e) {
    EXPECT_EQ(e.kind(), TransportError::Kind::not_found) << e.what();
  }
}

}  // namespace
}  // namespace radbake
