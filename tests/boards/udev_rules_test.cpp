// boards/udev/60-radbake.rules cannot include radbake/usb_identity.h, so this checks that it names
// the same VID:PID: in every rule, and in any VID:PID its comments mention.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "radbake/usb_identity.h"

namespace radbake {
namespace {

std::string hex4(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value);  // as sysfs spells idVendor and idProduct
  return text;
}

TEST(UdevRules, NameTheSharedUsbIdInEveryRule) {
  std::ifstream file(RADBAKE_UDEV_RULES);
  ASSERT_TRUE(file) << "cannot read " << RADBAKE_UDEV_RULES;
  const std::string vid = hex4(kUsbVendorId);
  const std::string pid = hex4(kUsbProductId);
  const std::regex subsystem(R"re(SUBSYSTEM=="([^"]*)")re");
  const std::regex id_match(R"re(ATTRS?\{id(Vendor|Product)\}=="([^"]*)")re");
  const std::regex mentioned(R"re(\b([0-9A-Fa-f]{4}):([0-9A-Fa-f]{4})\b)re");
  std::set<std::string> subsystems;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    if (line.starts_with("#")) {
      for (std::sregex_iterator m(line.begin(), line.end(), mentioned), end; m != end; ++m)
        EXPECT_EQ((*m)[1].str() + ":" + (*m)[2].str(), vid + ":" + pid) << "line " << number << ": " << line;
      continue;
    }
    std::smatch s;
    if (!std::regex_search(line, s, subsystem)) continue;
    subsystems.insert(s[1].str());
    int vendors = 0, products = 0;
    for (std::sregex_iterator m(line.begin(), line.end(), id_match), end; m != end; ++m) {
      const bool vendor = (*m)[1] == "Vendor";
      ++(vendor ? vendors : products);
      EXPECT_EQ((*m)[2].str(), vendor ? vid : pid) << "line " << number << ": " << line;
    }
    EXPECT_EQ(vendors, 1) << "line " << number << " must match the VID once: " << line;
    EXPECT_EQ(products, 1) << "line " << number << " must match the PID once: " << line;
  }
  // The nodes the host opens: libusb's device node, hidraw, and the CDC-ACM tty.
  EXPECT_EQ(subsystems, (std::set<std::string>{"hidraw", "tty", "usb"}));
}

}  // namespace
}  // namespace radbake
