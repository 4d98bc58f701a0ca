#include "transport/usb_interface.h"

#include <gtest/gtest.h>
#include <libusb.h>

#include <deque>
#include <vector>

namespace radbake {
namespace {

// Builds the structs libusb would fill from a device's configuration descriptor. Deques keep
// the addresses stable while the descriptors point into one another.
class FakeConfig {
 public:
  // One interface setting; endpoints as {address, transfer type, wMaxPacketSize}.
  struct Endpoint {
    std::uint8_t address;
    std::uint8_t type;
    std::uint16_t max_packet;
  };
  void add_setting(std::uint8_t number, std::uint8_t alt, std::uint8_t interface_class, const std::vector<Endpoint>& endpoints) {
    auto& storage = endpoint_storage_.emplace_back();
    for (const auto& e : endpoints) {
      libusb_endpoint_descriptor d{};
      d.bLength = LIBUSB_DT_ENDPOINT_SIZE;
      d.bDescriptorType = LIBUSB_DT_ENDPOINT;
      d.bEndpointAddress = e.address;
      d.bmAttributes = e.type;
      d.wMaxPacketSize = e.max_packet;
      storage.push_back(d);
    }
    libusb_interface_descriptor s{};
    s.bLength = LIBUSB_DT_INTERFACE_SIZE;
    s.bDescriptorType = LIBUSB_DT_INTERFACE;
    s.bInterfaceNumber = number;
    s.bAlternateSetting = alt;
    s.bNumEndpoints = static_cast<std::uint8_t>(storage.size());
    s.bInterfaceClass = interface_class;
    s.endpoint = storage.empty() ? nullptr : storage.data();
    if (alt == 0) settings_.emplace_back();
    settings_.back().push_back(s);
  }
  const libusb_config_descriptor& get() {
    interfaces_.clear();
    for (auto& settings : settings_) {
      libusb_interface i{};
      i.altsetting = settings.data();
      i.num_altsetting = static_cast<int>(settings.size());
      interfaces_.push_back(i);
    }
    config_ = libusb_config_descriptor{};
    config_.bNumInterfaces = static_cast<std::uint8_t>(interfaces_.size());
    config_.interface = interfaces_.data();
    return config_;
  }

 private:
  std::deque<std::vector<libusb_endpoint_descriptor>> endpoint_storage_;
  std::deque<std::vector<libusb_interface_descriptor>> settings_;
  std::vector<libusb_interface> interfaces_;
  libusb_config_descriptor config_{};
};

constexpr std::uint8_t bulk = LIBUSB_TRANSFER_TYPE_BULK;
constexpr std::uint8_t interrupt = LIBUSB_TRANSFER_TYPE_INTERRUPT;
constexpr std::uint8_t vendor = LIBUSB_CLASS_VENDOR_SPEC;

TEST(UsbInterface, FindsTheVendorBulkPairAndItsPacketSizes) {
  FakeConfig config;
  config.add_setting(0, 0, vendor, {{0x01, bulk, 64}, {0x81, bulk, 64}});
  const auto found = find_vendor_bulk_interface(config.get());
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->interface_number, 0);
  EXPECT_EQ(found->alt_setting, 0);
  EXPECT_EQ(found->endpoint_out, 0x01);
  EXPECT_EQ(found->endpoint_in, 0x81);
  EXPECT_EQ(found->max_packet_out, 64);
  EXPECT_EQ(found->max_packet_in, 64);
}

TEST(UsbInterface, SkipsOtherClassesInACompositeDevice) {
  FakeConfig config;
  config.add_setting(0, 0, LIBUSB_CLASS_HID, {{0x81, interrupt, 64}, {0x01, interrupt, 64}});
  config.add_setting(1, 0, LIBUSB_CLASS_DATA, {{0x02, bulk, 64}, {0x82, bulk, 64}});  // CDC data
  config.add_setting(2, 0, vendor, {{0x85, interrupt, 8}, {0x03, bulk, 512}, {0x84, bulk, 512}});
  const auto found = find_vendor_bulk_interface(config.get());
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->interface_number, 2);
  EXPECT_EQ(found->endpoint_out, 0x03);
  EXPECT_EQ(found->endpoint_in, 0x84);
  EXPECT_EQ(found->max_packet_out, 512);
  EXPECT_EQ(found->max_packet_in, 512);
}

TEST(UsbInterface, NeedsExactlyOneBulkEndpointEachWay) {
  FakeConfig two_in;
  two_in.add_setting(0, 0, vendor, {{0x01, bulk, 64}, {0x81, bulk, 64}, {0x82, bulk, 64}});
  EXPECT_FALSE(find_vendor_bulk_interface(two_in.get()).has_value());
  FakeConfig only_in;
  only_in.add_setting(0, 0, vendor, {{0x81, bulk, 64}});
  EXPECT_FALSE(find_vendor_bulk_interface(only_in.get()).has_value());
  FakeConfig interrupt_only;
  interrupt_only.add_setting(0, 0, vendor, {{0x01, interrupt, 64}, {0x81, interrupt, 64}});
  EXPECT_FALSE(find_vendor_bulk_interface(interrupt_only.get()).has_value());
  FakeConfig no_interfaces;
  EXPECT_FALSE(find_vendor_bulk_interface(no_interfaces.get()).has_value());
}

TEST(UsbInterface, FindsAnAlternateSetting) {
  FakeConfig config;
  config.add_setting(0, 0, vendor, {});  // bandwidth-free default setting
  config.add_setting(0, 1, vendor, {{0x02, bulk, 64}, {0x83, bulk, 64}});
  const auto found = find_vendor_bulk_interface(config.get());
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->alt_setting, 1);
  EXPECT_EQ(found->endpoint_out, 0x02);
  EXPECT_EQ(found->endpoint_in, 0x83);
}

TEST(UsbInterface, PacketSizeIgnoresTheHighBandwidthBitsAndRefusesZero) {
  FakeConfig config;
  config.add_setting(0, 0, vendor, {{0x01, bulk, 0x1840}, {0x81, bulk, 0x0840}});
  const auto found = find_vendor_bulk_interface(config.get());
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->max_packet_out, 0x40);
  EXPECT_EQ(found->max_packet_in, 0x40);
  FakeConfig zero;
  zero.add_setting(0, 0, vendor, {{0x01, bulk, 0}, {0x81, bulk, 64}});
  EXPECT_FALSE(find_vendor_bulk_interface(zero.get()).has_value());
}

}  // namespace
}  // namespace radbake
