// The main of every QEMU board: the firmware's session (firmware/session) over the board's UART,
// in static memory sized by the board's description (board.h), run by the boards' one loop
// (firmware/board/board_loop.h) with the UART as its port.
//
// When the launcher asks (boot parameters), the loop also times each shot (one session_poll) with
// SysTick and prints the ticks of every shot over semihosting, and a summary when a solve ends:
// under QEMU's -icount ticks are proportional to instructions (see instruction_counter.h), with a
// calibration loop and an empty window printed at boot to convert them. Shots are printed one by
// one because the host must round each to whole instructions: a window's ticks depend on where in
// a tick it starts, and only the rounded count is the same on every run (scripts/bench-qemu).
#include <stddef.h>
#include <stdint.h>

#include "board.h"
#include "board/board_loop.h"
#include "board_link.h"
#include "boot_parameters.h"
#include "instruction_counter.h"
#include "semihosting.h"
#include "session/session.h"

namespace {

using namespace radbake;

// The board's memory, placed by the linker script; nothing is allocated at run time.
fw::SessionStorage<board::kArenaBytes, board::kMaxPayload> g_memory;
fw::Session g_session;

extern "C" void radbake_board_link_write(void*, const uint8_t* bytes, size_t length) { board::link_write(bytes, length); }

struct Counts {
  uint32_t shots_at_start = 0;
  uint32_t poll_ticks = 0;
};

// A million instructions: as long as fits the 24-bit counter at 2^8 ns per instruction on the
// fastest clock here (50 MHz: 12.8 million ticks), so the ratio is known to about 10^-6.
// Ticks of a window with nothing in it, timed as the port below times a shot (the same two calls
// to another file's counter_now): what the host takes off each shot for the counter reads.
uint32_t empty_window_ticks() {
  const uint32_t start = board::counter_now();
  return board::counter_elapsed(start, board::counter_now());
}

void report_calibration() {
  constexpr uint32_t kShort = 1000, kLong = 501000;
  const uint32_t short_ticks = board::counter_loop_ticks(kShort);
  const uint32_t long_ticks = board::counter_loop_ticks(kLong);
  char line[128];
  char* end = board::append_hex_field(line, "radbake-calibration instructions", 2 * (kLong - kShort));
  end = board::append_hex_field(end, "ticks", long_ticks - short_ticks);
  end = board::append_hex_field(end, "empty_window_ticks", empty_window_ticks());
  end[0] = '\n', end[1] = '\0';
  board::semihosting_write(line);
}

void report_shot(uint32_t ticks) {
  char line[40];
  char* end = board::append_hex_field(line, "radbake-shot ticks", ticks);
  end[0] = '\n', end[1] = '\0';
  board::semihosting_write(line);
}

void report_counts(const fw::Session& session, const Counts& counts) {
  char line[128];
  char* end = board::append_hex_field(line, "radbake-counts patches", session.patch_count);
  end = board::append_hex_field(end, "channels", session.channel_count);
  end = board::append_hex_field(end, "streaming", session.mode == protocol::SolveMode::streaming ? 1u : 0u);
  end = board::append_hex_field(end, "shots", session.solver.report.shots - counts.shots_at_start);
  end = board::append_hex_field(end, "ticks", counts.poll_ticks);
  end[0] = '\n', end[1] = '\0';
  board::semihosting_write(line);
}

// The UART as the loop's port, and the instruction counter around each shot.
struct UartPort {
  static constexpr size_t kReadBytes = 32;
  bool counting;
  Counts counts;
  protocol::TargetState previous;

  size_t read(fw::Session&, uint8_t* bytes, size_t capacity) {
    size_t n = 0;
    while (n < capacity && board::link_read(&bytes[n])) ++n;
    return n;
  }
  void wait(fw::Session&) { board::link_wait(); }
  // The timed window is exactly one session_poll and its call.
  void shot(fw::Session& session) {
    const uint32_t start = board::counter_now();
    fw::session_poll(session, 1);
    const uint32_t ticks = board::counter_elapsed(start, board::counter_now());
    counts.poll_ticks += ticks;
    if (counting) report_shot(ticks);
  }
  // A solve starts when SOLVE is answered and ends in a shot (or in SOLVE itself).
  void turn_done(fw::Session& session) {
    const protocol::TargetState state = session.state;
    if (state != previous && counting) {
      if (previous != protocol::TargetState::solving && previous != protocol::TargetState::need_column &&
          (state == protocol::TargetState::solving || state == protocol::TargetState::need_column))
        counts = Counts{session.solver.report.shots, 0};
      if (state == protocol::TargetState::done) report_counts(session, counts);
    }
    previous = state;
  }
};

}  // namespace

extern "C" [[noreturn]] void radbake_board_main() {
  board::init();
  board::counter_start();
  const bool counting = board::g_boot_parameters.report_counts == 1;
  if (counting) report_calibration();

  // A launcher writes a fresh random nonce every boot; without one (a debugger's plain load) every
  // boot looks alike, which the protocol tolerates but cannot then detect as a reset.
  const fw::SessionIdentity identity = fw::board_session_identity(board::kTargetName, RADBAKE_BUILD_ID, protocol::LinkKind::uart,
                                                                  fw::session_id_from(board::g_boot_parameters.nonce));
  fw::session_init(g_session, identity, g_memory.memory(board::kWindow), fw::LinkWriter{nullptr, radbake_board_link_write});

  UartPort port{counting, Counts{}, g_session.state};
  fw::board_loop_run(g_session, port);
}
