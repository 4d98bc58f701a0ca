// The Pico image (boards/rp2040-pico, its UF2) under rp2040js: tools/rp2040js/pico.mjs started for
// one test, its USB interfaces on two loopback TCP ports once it has enumerated the image. What
// it printed after that (the instructions it ran, anything rp2040js warned of) goes to the test's
// log when it ends.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "target/child_process.h"
#include "transport/target_spec.h"

namespace radbake::testing {

// The UF2 the harness runs: $RADBAKE_QEMU_IMAGES_DIR (or the build's configured images folder)
// /rp2040-pico/boards/rp2040-pico/radbake-rp2040-pico.uf2.
std::string pico_image_path();

// Why this machine cannot run the harness (no node, rp2040js not installed, no image), or "".
std::string pico_harness_missing();

// `node pico.mjs IMAGE ARGS... 2>&1`, run to its end: its exit status and everything it printed.
struct HarnessRun {
  int status = -1;
  std::string output;
};
HarnessRun run_pico_harness(const std::vector<std::string>& args, const std::string& image = pico_image_path());

class PicoHarness {
 public:
  // Starts the harness and waits (up to two minutes: node, the boot and the enumeration on a
  // loaded machine) for it to announce its ports; throws std::runtime_error with what it printed
  // when it exits or stays silent instead.
  explicit PicoHarness(const std::vector<std::string>& args = {});
  ~PicoHarness();
  PicoHarness(const PicoHarness&) = delete;
  PicoHarness& operator=(const PicoHarness&) = delete;

  TcpTarget bulk() const { return {"127.0.0.1", bulk_port_}; }
  TcpTarget hid() const { return {"127.0.0.1", hid_port_}; }
  std::string bulk_spec() const { return "tcp:127.0.0.1:" + std::to_string(bulk_port_); }
  std::string hid_spec() const { return "tcp:127.0.0.1:" + std::to_string(hid_port_); }
  // The harness's "usb: ..." line: what enumeration found (ids, strings, configuration).
  const std::string& usb() const { return usb_; }

 private:
  std::string read_line(int timeout_ms);
  int stderr_ = -1;
  std::string buffered_;
  std::uint16_t bulk_port_ = 0, hid_port_ = 0;
  std::string usb_;
  std::unique_ptr<ChildProcess> child_;
};

}  // namespace radbake::testing
