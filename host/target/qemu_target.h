// A firmware image running under qemu-system-arm, as a transport: `--target qemu:BOARD`.
//
// The launcher makes a listening socket on 127.0.0.1 (port 0: the kernel picks a free one, so no
// race with another program), hands it to QEMU as its UART's chardev (-chardev socket,fd=0,
// server=on,wait=on: QEMU starts the guest only once the host has connected), connects to it and
// is from then on a TCP link to the board's UART. Every boot gets a fresh random nonce written
// into the image's boot parameters (QEMU's generic loader), which becomes the session id.
// QEMU is killed and reaped when the object is destroyed, on every exit path (ChildProcess).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "target/child_process.h"
#include "transport/target_spec.h"
#include "transport/tcp_transport.h"
#include "transport/transport.h"

namespace radbake {

struct QemuBoard {
  const char* name;      // as in qemu:NAME
  const char* folder;    // boards/<folder>, and the cross build's directory name
  const char* machine;   // qemu-system-arm -M
  const char* image;     // the ELF the board's build makes
  double core_clock_hz;  // what its clock driver sets (boards/qemu-*/clock.cpp), which SysTick counts
};

// The -icount shift instructions are counted at: 2^8 ns per instruction gives SysTick 12.8 ticks
// per instruction on the M3 (50 MHz) and 4.096 on the M0 (16 MHz), above the 2 that makes each
// window's rounding exact (target/instruction_counts.h), with a 10^6-instruction calibration loop
// still inside the 24-bit counter (boards/cortex-m-common/main.cpp).
constexpr int kCountingIcountShift = 8;

// SysTick ticks per instruction on `board` under -icount shift=`shift`: its core clock × 2^shift ns.
double ticks_per_instruction(const QemuBoard& board, int shift);

// The boards there are images for; nullptr for another name.
const QemuBoard* find_qemu_board(std::string_view name);
const std::vector<QemuBoard>& qemu_boards();

// Where a board's image is: $RADBAKE_QEMU_IMAGES_DIR, else the directory the host build was
// configured with (CMake cache RADBAKE_QEMU_IMAGES_DIR, default build/), then
// <dir>/<folder>/boards/<folder>/<image>: the layout of the boards' presets.
std::string qemu_image_path(const QemuBoard& board);

struct QemuOptions {
  std::string qemu = "qemu-system-arm";  // found on PATH unless a path
  std::string image;                     // empty: qemu_image_path(board)
  // Count instructions: -icount shift=N,sleep=off, so the virtual clock advances 2^N ns per
  // instruction and the board's SysTick counts them (boards/cortex-m-common/instruction_counter.h).
  std::optional<int> icount_shift;
  // Where the image's semihosting output (the counters) goes; empty: no semihosting, and the
  // image is told not to use it.
  std::string counts_file;
  std::chrono::milliseconds start_timeout{5000};  // for QEMU to take the connection
};

class QemuMachine final : public Transport {
 public:
  // Throws std::invalid_argument for an unknown board (naming the known ones), TransportError
  // not_found when the image or QEMU is missing (saying how to build it), io when QEMU exits
  // before it serves the link (with what QEMU said).
  explicit QemuMachine(const QemuTarget& target, QemuOptions options = {});
  ~QemuMachine() override;
  QemuMachine(const QemuMachine&) = delete;
  QemuMachine& operator=(const QemuMachine&) = delete;

  std::string describe() const override;  // "qemu:m3"
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override;

  const QemuBoard& board() const { return *board_; }
  const std::string& image() const { return image_; }
  // The QEMU command line, for messages and logs.
  const std::vector<std::string>& command() const { return command_; }
  // QEMU's process id while it runs, else -1.
  pid_t pid() const { return child_ ? child_->pid() : -1; }
  // Ends QEMU now (as a crash would); later reads and writes report `gone`.
  void kill();

 private:
  const QemuBoard* board_;
  std::string image_;
  std::vector<std::string> command_;
  int stderr_ = -1;  // QEMU's stderr, read when it fails to start
  std::unique_ptr<ChildProcess> child_;
  std::unique_ptr<TcpTransport> link_;
};

}  // namespace radbake
