// boards/udev/60-radbake.rules cannot include radbake/usb_identity.h, so this checks that it names
// the same VID:PID: in every rule, and in any VID:PID its comments mention. (Read with plain string
// scanning: GCC 12's <regex> trips -Wmaybe-uninitialized in the sanitizer build, -O1.)
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "radbake/usb_identity.h"

namespace radbake {
namespace {

std::string hex4(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value);  // as sysfs spells idVendor and idProduct
  return text;
}

// The value of every `KEY"VALUE"` in the line (KEY includes the ==" before the value).
std::vector<std::string> values_after(const std::string& line, const std::string& key) {
  std::vector<std::string> values;
  for (std::size_t at = line.find(key); at != std::string::npos; at = line.find(key, at + 1)) {
    const std::size_t begin = at + key.size(), end = line.find('"', begin);
    if (end != std::string::npos) values.push_back(line.substr(begin, end - begin));
  }
  return values;
}

bool hex_run(const std::string& s, std::size_t at) {
  if (at + 4 > s.size()) return false;
  for (std::size_t k = at; k < at + 4; ++k)
    if (!std::isxdigit(static_cast<unsigned char>(s[k]))) return false;
  return true;
}

// Every HHHH:HHHH standing alone (not inside a longer run of letters or digits).
std::vector<std::string> id_pairs(const std::string& line) {
  std::vector<std::string> pairs;
  const auto word = [&](std::size_t k) { return k < line.size() && std::isalnum(static_cast<unsigned char>(line[k])); };
  for (std::size_t colon = line.find(':'); colon != std::string::npos; colon = line.find(':', colon + 1)) {
    if (colon < 4 || !hex_run(line, colon - 4) || !hex_run(line, colon + 1)) continue;
    if ((colon > 4 && word(colon - 5)) || word(colon + 5)) continue;
    pairs.push_back(line.substr(colon - 4, 9));
  }
  return pairs;
}

TEST(UdevRules, ScanningFindsWhatItIsAskedFor) {
  EXPECT_EQ(values_after(R"(A{idVendor}=="12ab", B{idVendor}=="cd")", "{idVendor}==\""),
            (std::vector<std::string>{"12ab", "cd"}));
  EXPECT_EQ(id_pairs("# see 1209:0002 and dead:BEEF, not 12091:0002 or x1209:00021"),
            (std::vector<std::string>{"1209:0002", "dead:BEEF"}));
}

TEST(UdevRules, NameTheSharedUsbIdInEveryRule) {
  std::ifstream file(RADBAKE_UDEV_RULES);
  ASSERT_TRUE(file) << "cannot read " << RADBAKE_UDEV_RULES;
  const std::string vid = hex4(kUsbVendorId);
  const std::string pid = hex4(kUsbProductId);
  const std::string bootrom = hex4(kRp2040BootromVendorId) + ":" + hex4(kRp2040BootromProductId);
  std::set<std::string> subsystems, bootrom_subsystems;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    if (line.starts_with("#")) {
      for (const std::string& pair : id_pairs(line))
        EXPECT_TRUE(pair == vid + ":" + pid || pair == bootrom) << "line " << number << ": " << line;
      continue;
    }
    const std::vector<std::string> subsystem = values_after(line, "SUBSYSTEM==\"");
    if (subsystem.empty()) continue;
    const std::vector<std::string> vendors = values_after(line, "{idVendor}==\"");
    const std::vector<std::string> products = values_after(line, "{idProduct}==\"");
    ASSERT_EQ(vendors.size(), 1u) << "line " << number << " must match one VID: " << line;
    ASSERT_EQ(products.size(), 1u) << "line " << number << " must match one PID: " << line;
    if (vendors.front() + ":" + products.front() == bootrom) {
      bootrom_subsystems.insert(subsystem.front());
      continue;
    }
    subsystems.insert(subsystem.front());
    EXPECT_EQ(vendors.front(), vid) << "line " << number << ": " << line;
    EXPECT_EQ(products.front(), pid) << "line " << number << ": " << line;
  }
  // The nodes the host opens: libusb's device node, hidraw, and the CDC-ACM tty; of the boot
  // ROM's, only the device node (radbake flash speaks PICOBOOT through libusb).
  EXPECT_EQ(subsystems, (std::set<std::string>{"hidraw", "tty", "usb"}));
  EXPECT_EQ(bootrom_subsystems, (std::set<std::string>{"usb"}));
}

}  // namespace
}  // namespace radbake
