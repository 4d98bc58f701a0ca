// The emulator board's main: the firmware's session over stdin/stdout, a pseudo-terminal, a
// TCP socket on loopback, or the firmware's USB device stack served over usb-redir.
//
//   radbake-emulator [--profile 16k|64k|264k] [--arena-bytes N]
//                    [--link stdio|pty|tcp:PORT|usbredir:PORT] [--session ID]
//                    [--bootrom none|model] [--bootrom-vanish-after N]
//
// With --link pty it prints the terminal's path on stderr ("pty: /dev/pts/N"); with tcp it
// listens on 127.0.0.1:PORT (0: any free port, printed as "tcp: PORT") and serves one host.
// usbredir:PORT listens the same way ("usbredir: PORT") for one usb-redir peer, such as QEMU's
// `-chardev socket,id=C,host=127.0.0.1,port=PORT -device usb-redir,chardev=C`: the board is the
// server, as with tcp, so a port of 0 cannot race, and QEMU, started after it, connects.
//
// --bootrom model (usbredir only): the reset interface's BOOTSEL request makes the board leave
// the bus (its usb-redir connection closes) and come back on the same port as the RP2040's boot
// ROM, 2e8a:0003 with the PICOBOOT interface (bootrom_usbredir.h), serving the boot ROM model's
// 2 MiB flash. Its REBOOT boots the flash: the board comes back as radbake firmware reporting the
// build id of the image written there (its build-id record, radbake/build_id_record.h); a flash
// without one (nothing written, or a write cut short) boots into BOOTSEL again, as a board with
// no valid image does. --bootrom-vanish-after N: the first boot ROM leaves the bus mid-flash once
// N WRITE commands were acknowledged, and the board is then plugged back in BOOTSEL (the
// fault spent), as the error `radbake flash` gives tells a user to do. QEMU's usb-redir chardev
// (reconnect=1) connects again to each; the serial number stays the same throughout.
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "board.h"
#include "bootrom_usbredir.h"
#include "flash/uf2_image.h"
#include "board/board_loop.h"
#include "session/session.h"
#include "usb/descriptors.h"
#include "usb/usb_config.h"
#include "usb/usbd.h"
#include "usb_link.h"
#include "usbredir_dcd.h"

namespace {

using namespace radbake;

struct Options {
  emulator::Profile profile = emulator::kProfiles[2];
  std::string link = "stdio";
  uint32_t session = 0;
  bool bootrom = false;
  std::optional<int> vanish_after_writes;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "radbake-emulator: %s\nusage: radbake-emulator [--profile 16k|64k|264k] [--arena-bytes N] "
               "[--link stdio|pty|tcp:PORT|usbredir:PORT] [--session ID] [--bootrom none|model] "
               "[--bootrom-vanish-after N]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (k + 1 >= argc) usage(("missing value after " + arg).c_str());
    const std::string value = argv[++k];
    if (arg == "--profile") {
      bool found = false;
      for (const auto& p : emulator::kProfiles)
        if (value == p.name) o.profile = p, found = true;
      if (!found) usage(("unknown profile " + value).c_str());
    } else if (arg == "--arena-bytes") {
      char* end = nullptr;
      const unsigned long n = std::strtoul(value.c_str(), &end, 10);
      if (*end != '\0' || n < 64 || n > emulator::kArenaBytesMax)
        usage(("--arena-bytes must be 64.." + std::to_string(emulator::kArenaBytesMax)).c_str());
      o.profile.arena_bytes = n;
    } else if (arg == "--link") {
      o.link = value;
    } else if (arg == "--bootrom") {
      if (value != "none" && value != "model") usage(("--bootrom must be none or model, not " + value).c_str());
      o.bootrom = value == "model";
    } else if (arg == "--bootrom-vanish-after") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (*end != '\0' || n < 0 || n > 512) usage("--bootrom-vanish-after must be 0..512 (WRITE commands)");
      o.vanish_after_writes = static_cast<int>(n);
    } else if (arg == "--session") {
      o.session = static_cast<uint32_t>(std::strtoul(value.c_str(), nullptr, 0));
    } else {
      usage(("unknown option " + arg).c_str());
    }
  }
  return o;
}

// The board's static memory, as a linker script would place it.
fw::SessionStorage<emulator::kArenaBytesMax, emulator::kMaxPayload> g_memory;
fw::Session g_session;

struct Link {
  int in = -1, out = -1;
};

void write_all(void* context, const uint8_t* bytes, size_t length) {
  const int fd = static_cast<Link*>(context)->out;
  while (length > 0) {
    const ssize_t n = ::write(fd, bytes, length);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) std::exit(0);  // the host is gone: nothing left to serve
    bytes += n;
    length -= static_cast<size_t>(n);
  }
}

// Listens on 127.0.0.1:port (0: any free one), says which on stderr ("label: PORT") and accepts
// one peer.
int accept_one(int port, const char* label) {
  const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only, never another host
  address.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener, 1) != 0)
    usage(("cannot listen on 127.0.0.1:" + std::to_string(port)).c_str());
  socklen_t length = sizeof address;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  std::fprintf(stderr, "%s: %d\n", label, ntohs(address.sin_port));
  std::fflush(stderr);
  const int connection = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
  ::close(listener);
  if (connection < 0) usage("accept failed");
  return connection;
}

Link open_link(const std::string& spec) {
  if (spec == "stdio") return {STDIN_FILENO, STDOUT_FILENO};
  if (spec == "pty") {
    int master = -1, slave = -1;
    char name[128];
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) usage("cannot open a pseudo-terminal");
    termios raw{};
    ::tcgetattr(slave, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(slave, TCSANOW, &raw);
    std::fprintf(stderr, "pty: %s\n", name);
    std::fflush(stderr);
    // The slave stays open here too, so the master does not see a hangup between two hosts.
    return {master, master};
  }
  if (spec.rfind("tcp:", 0) == 0) {
    const int connection = accept_one(std::atoi(spec.c_str() + 4), "tcp");
    return {connection, connection};
  }
  usage(("unknown link " + spec).c_str());
}

// A byte stream (stdin, a pseudo-terminal, a TCP connection) as the loop's port. The host hanging
// up ends the board: nothing is left to serve.
struct StreamPort {
  static constexpr size_t kReadBytes = 4096;
  int in;

  size_t read(fw::Session&, uint8_t* bytes, size_t capacity) {
    if (!wait_readable(0)) return 0;
    const ssize_t n = ::read(in, bytes, capacity);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) std::exit(0);  // the host hung up
    return n > 0 ? static_cast<size_t>(n) : 0;
  }
  void wait(fw::Session&) { wait_readable(1000); }
  // Eight shots a turn: the host program's turns cost system calls a board's do not.
  void shot(fw::Session& session) { fw::session_poll(session, 8); }

  bool wait_readable(int timeout_ms) const {
    pollfd p{in, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0 && errno != EINTR) std::exit(1);
    return ready > 0;
  }
};

uint32_t boot_session(uint32_t requested) {
  if (requested != 0) return requested;
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return fw::session_id_from(static_cast<uint32_t>(now.tv_nsec) * 2654435761u ^ static_cast<uint32_t>(::getpid()) << 16);
}

// The serial number: the board's "unique id" is "RBEM" and its port, so an emulator started again
// on the same port keeps its serial and two on different ports differ.
uint8_t g_usb_id[6] = {'R', 'B', 'E', 'M'};
emulator::UsbLink g_usb_link;

// The session behind the USB stack, the stack behind usb-redir, run by the boards' loop with
// usb-redir as its port (usb_link.h), reporting `build_id`. The peer hanging up is the device
// unplugged: like the other links, the board then exits. True when the board left the bus for
// the boot ROM (the BOOTSEL request, with --bootrom model).
bool serve_firmware(const Options& options, int connection, uint32_t build_id) {
  sockaddr_in address{};
  socklen_t length = sizeof address;
  ::getsockname(connection, reinterpret_cast<sockaddr*>(&address), &length);
  g_usb_id[4] = static_cast<uint8_t>(ntohs(address.sin_port) >> 8);
  g_usb_id[5] = static_cast<uint8_t>(ntohs(address.sin_port));
  static const fw::usb::UsbIdentity usb{"radbake emulator",
                                        fw::usb::bcd_release(fw::kFirmwareMajor, fw::kFirmwareMinor, fw::kFirmwarePatch),
                                        g_usb_id, sizeof g_usb_id};
  emulator::usbredir_attach(connection);
  fw::usb::usbd_init(usb);

  // usb_bulk until the host speaks on the HID interface: usb_link switches the session's link.
  const fw::SessionIdentity identity = fw::board_session_identity(emulator::kTargetName, build_id, protocol::LinkKind::usb_bulk,
                                                                  boot_session(options.session));
  // The window: as many answers as the USB stack's send queue holds, as on the Pico.
  const fw::SessionMemory memory = g_memory.memory(fw::window_for_answer_queue(fw::usb::config::kTxQueueBytes),
                                                   options.profile.arena_bytes, options.profile.max_payload);
  g_usb_link = {};
  fw::session_init(g_session, identity, memory, emulator::usb_link_writer(g_usb_link));
  emulator::UsbRedirPort usb_port{g_usb_link, connection};
  emulator::g_bootsel = {options.bootrom, false};
  while (!usb_port.unplugged && !emulator::g_bootsel.asked) fw::board_loop_turn(g_session, usb_port);
  // The request's status stage is queued: out with it (a second at most), then off the bus.
  for (int k = 0; k < 100 && !usb_port.unplugged && (emulator::usbredir_poll_events() & POLLOUT) != 0; ++k) {
    pollfd p{connection, POLLOUT, 0};
    ::poll(&p, 1, 10);
    if (!emulator::usbredir_service()) usb_port.unplugged = true;
  }
  emulator::usbredir_detach();  // closes the connection
  return !usb_port.unplugged;
}

// The serial number as the firmware's descriptors spell the unique id (hex, upper case), so
// the boot ROM and the firmware are one board to the host.
std::string usb_serial() {
  std::string out;
  char two[3];
  for (uint8_t b : g_usb_id) std::snprintf(two, sizeof two, "%02X", b), out += two;
  return out;
}

int serve_usbredir(const Options& options, int port) {
  int connection = accept_one(port, "usbredir");
  sockaddr_in address{};
  socklen_t length = sizeof address;
  ::getsockname(connection, reinterpret_cast<sockaddr*>(&address), &length);
  port = ntohs(address.sin_port);  // the one taken, when any free one was asked for
  uint32_t build_id = RADBAKE_BUILD_ID;
  std::vector<uint8_t> rom_flash;  // the boot ROM model's flash, kept across its sessions
  std::optional<int> vanish_after = options.vanish_after_writes;
  for (;;) {  // each pass: the firmware until BOOTSEL, the boot ROM until it boots an image
    if (!serve_firmware(options, connection, build_id)) return 0;
    for (;;) {  // the boot ROM, once per time it is plugged in
      connection = accept_one(port, "usbredir (boot ROM)");
      flash::PicobootModel model;
      if (!rom_flash.empty()) model.flash = std::move(rom_flash);
      model.vanish_after_writes = vanish_after;
      vanish_after.reset();  // one board, one fault
      const emulator::BootromExit exit = emulator::serve_bootrom(connection, model, usb_serial());
      ::close(connection);
      rom_flash = std::move(model.flash);
      if (exit == emulator::BootromExit::unplugged) return 0;
      if (exit == emulator::BootromExit::vanished) {
        std::fprintf(stderr, "radbake-emulator: boot ROM: left the bus after %zu commands; plugged back in BOOTSEL\n",
                     model.commands.size());
        continue;
      }
      // Rebooted: the image's build id, or BOOTSEL again when the flash holds no radbake image.
      if (const auto id = flash::find_build_id(rom_flash)) {
        std::fprintf(stderr, "radbake-emulator: boot ROM: rebooted into the flashed image, build %08x\n", *id);
        build_id = *id;
        break;
      }
      std::fprintf(stderr, "radbake-emulator: boot ROM: rebooted, but the flash holds no radbake image: BOOTSEL again\n");
    }
    connection = accept_one(port, "usbredir (firmware)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::signal(SIGPIPE, SIG_IGN);
  const Options options = parse(argc, argv);
  if (options.link.rfind("usbredir:", 0) == 0) return serve_usbredir(options, std::atoi(options.link.c_str() + 9));
  if (options.bootrom || options.vanish_after_writes) usage("--bootrom and --bootrom-vanish-after need --link usbredir:PORT");
  Link link = open_link(options.link);

  const fw::SessionIdentity identity = fw::board_session_identity(
      emulator::kTargetName, RADBAKE_BUILD_ID, options.link == "pty" ? protocol::LinkKind::uart : protocol::LinkKind::byte_stream,
      boot_session(options.session));
  // The window: the operating system's pipe, pty or socket buffers hold the requests in flight, and
  // a window's answers (60 bytes each) fit them, so neither side's write blocks the other's.
  const fw::SessionMemory memory = g_memory.memory(protocol::kMaxWindow, options.profile.arena_bytes,
                                                   options.profile.max_payload);
  fw::session_init(g_session, identity, memory, fw::LinkWriter{&link, write_all});

  StreamPort port{link.in};
  fw::board_loop_run(g_session, port);
}
