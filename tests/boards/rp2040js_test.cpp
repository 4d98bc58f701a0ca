// The Pico image (boards/rp2040-pico) running under rp2040js (tools/rp2040js/pico.mjs): it boots
// from boot stage 2, enumerates as the project's device with the flash id as its serial, bakes
// the Cornell box at draft over its bulk interface bit-identically to the emulator, bakes over HID,
// and keeps one session when the host moves between the two, as the emulator's USB board does.
// Its reset interface's BOOTSEL request reaches the boot ROM's reset_usb_boot.
// Also the two faults the first run found: the vector table (all 32 IRQ slots), and rp2040js's
// WFI with PRIMASK set, which the harness patches (and which is still there without the patch).
// Skipped, saying why, only when node, rp2040js or the image is missing (failed under scripts/test).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "analytic/analytic_scenes.h"
#include "bake/bake_state.h"
#include "bake/baker.h"
#include "fixed/fixed_solve.h"
#include "flash/uf2_image.h"
#include "pico_harness.h"
#include "radbake/protocol/messages.h"
#include "support/identical_solves.h"
#include "support/missing_tool.h"
#include "target/emulator_transport.h"
#include "target/remote_solve.h"
#include "target/target_link.h"
#include "transport/tcp_transport.h"

namespace radbake {
namespace {

using testing::PicoHarness;

#define SKIP_WITHOUT_HARNESS() RADBAKE_SKIP_FOR_MISSING_TOOL(testing::pico_harness_missing())

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("radbake-rp2040js-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The Cornell box (scenes/cornell-box.obj) baked on `target` into dir/NAME; its radiosity, exact.
std::vector<glm::dvec3> bake_on(const std::string& target, const std::filesystem::path& dir, const std::string& name,
                                bake::Quality quality, std::optional<double> patch_size, bake::BakeReport* report) {
  bake::BakeOptions o;
  o.scene = RADBAKE_PROJECT_SCENES "/cornell-box.obj";
  o.out = dir / name;
  o.target = target;
  o.quality = quality;
  o.patch_size = patch_size;
  o.cache_dir = dir / "cache";  // the form factors once for both bakes of a test
  *report = bake::Baker().bake(o).report;
  std::optional<bake::BakeState> state = bake::read_bake_state(o.out);
  if (!state) {
    ADD_FAILURE() << "no bake state in " << o.out;
    return {};
  }
  return state->radiosity;
}

void expect_same_radiosity(const std::vector<glm::dvec3>& got, const std::vector<glm::dvec3>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) ASSERT_EQ(got[k], want[k]) << "patch " << k;
}

TEST(Rp2040js, TheImageEnumeratesAsTheProjectsDeviceWithTheFlashIdAsItsSerial) {
  SKIP_WITHOUT_HARNESS();
  PicoHarness pico({"--unique-id", "0123456789abcdef"});
  EXPECT_NE(pico.usb().find("usb: 1209:0002 "), std::string::npos) << pico.usb();
  EXPECT_NE(pico.usb().find("'radbake' 'radbake rp2040-pico' serial 0123456789ABCDEF,"), std::string::npos) << pico.usb();
  EXPECT_NE(pico.usb().find("configuration 1 of 73 bytes, hid report descriptor 25 bytes"), std::string::npos) << pico.usb();
  TcpTransport bulk(pico.bulk());
  TargetLink link(bulk);
  const protocol::HelloReply& hello = link.handshake();
  EXPECT_STREQ(hello.target_name, "rp2040-pico");
  EXPECT_EQ(hello.link, protocol::LinkKind::usb_bulk);
  EXPECT_EQ(hello.max_payload, 4096u);
  // The build id record radbake flash reads from the UF2 is the one the running image reports.
  const flash::FlashImage image = flash::read_uf2(testing::pico_image_path());
  ASSERT_TRUE(image.build_id.has_value()) << "the image carries no build id record";
  EXPECT_EQ(hello.build_id, *image.build_id);
}

TEST(Rp2040js, EveryBootHasItsOwnSession) {
  SKIP_WITHOUT_HARNESS();
  std::uint32_t sessions[2] = {};
  for (std::uint32_t& session : sessions) {
    PicoHarness pico;
    TcpTransport bulk(pico.bulk());
    TargetLink link(bulk);
    session = link.handshake().session;
  }
  EXPECT_NE(sessions[0], sessions[1]) << "the session id comes from the ring oscillator's random bit";
}

// The reset interface's BOOTSEL request on the real image, sent as picotool sends it, ends in the
// boot ROM's reset_usb_boot through the ROM's own function table (the harness's stand-in ROM,
// tools/rp2040js/rom.mjs), with the host's wValue as the interfaces to disable, no activity pin,
// and interrupts masked. What the ROM does next (become 2e8a:0003) is not modelled; the emulator's
// boot ROM model takes that part in the USB guest test.
TEST(Rp2040js, TheBootselRequestEndsInTheBootRomsResetUsbBootWithTheHostsMask) {
  SKIP_WITHOUT_HARNESS();
  for (const char* mask : {"0", "5"}) {
    const testing::HarnessRun run = testing::run_pico_harness({"--request-bootsel", mask});
    EXPECT_EQ(run.status, 0) << run.output;
    const std::string sent = std::string("usb: BOOTSEL request (wValue 0x") + mask + ") sent to interface 2";
    const std::string called = std::string("rom: reset_usb_boot(gpio_activity_pin_mask 0x0, disable_interface_mask 0x") + mask +
                               "), interrupts masked\n";
    const std::size_t at_sent = run.output.find(sent), at_called = run.output.find(called);
    ASSERT_NE(at_sent, std::string::npos) << run.output;
    ASSERT_NE(at_called, std::string::npos) << run.output;
    EXPECT_LT(at_sent, at_called) << run.output;
    EXPECT_EQ(run.output.find("rom: the image looked up"), std::string::npos) << run.output;
  }
}

// The UF2's vector table (0x10000100, after boot2): the 16 system entries and 32 IRQ slots, each
// slot a Thumb address inside the image, not the first words of its code.
TEST(Rp2040js, TheVectorTableGivesEveryIrqSlotAHandler) {
  SKIP_WITHOUT_HARNESS();
  std::ifstream in(testing::pico_image_path(), std::ios::binary);
  const std::vector<unsigned char> uf2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(uf2.size() % 512, 0u);
  std::vector<unsigned char> flash;
  for (std::size_t at = 0; at < uf2.size(); at += 512) flash.insert(flash.end(), &uf2[at + 32], &uf2[at + 32 + 256]);
  const auto word = [&](std::size_t offset) {
    std::uint32_t w;
    std::memcpy(&w, &flash.at(offset + 3) - 3, 4);
    return w;
  };
  const std::uint32_t image_end = 0x10000000u + static_cast<std::uint32_t>(flash.size());
  for (int slot = 0; slot < 32; ++slot) {
    const std::uint32_t handler = word(0x100 + 4 * (16 + slot));
    EXPECT_TRUE((handler & 1) == 1 && handler > 0x10000100u && handler < image_end)
        << "IRQ " << slot << ": 0x" << std::hex << handler;
  }
}

// rp2040js takes a masked interrupt in WFI (ARMv6-M only wakes): without the harness's patch, the
// image's first sleep takes the USB controller's IRQ 5. When a release of rp2040js fixes this, this
// test fails and the patch (tools/rp2040js/chip.mjs) can go.
TEST(Rp2040js, WithoutTheWfiPatchRp2040jsTakesTheMaskedUsbInterrupt) {
  SKIP_WITHOUT_HARNESS();
  const testing::HarnessRun run = testing::run_pico_harness({"--no-wfi-patch"});
  EXPECT_EQ(run.status, 3) << run.output;
  EXPECT_NE(run.output.find("the core took IRQ 5 at pc"), std::string::npos) << run.output;
}

// The harness stands in for the boot ROM, so it refuses what the ROM would not boot: a boot2 whose
// CRC-32 is wrong (one bit of its code flipped), and a file that is not UF2, each named.
TEST(Rp2040js, TheHarnessRefusesABoot2WithABadCrcAndAFileThatIsNotUf2) {
  SKIP_WITHOUT_HARNESS();
  std::ifstream in(testing::pico_image_path(), std::ios::binary);
  std::vector<char> uf2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(uf2.size(), 512u);
  const auto dir = fresh_dir("refuses");
  uf2[32 + 10] ^= 0x04;  // the first block's payload is boot2
  std::ofstream(dir / "bad-crc.uf2", std::ios::binary).write(uf2.data(), static_cast<std::streamsize>(uf2.size()));
  const testing::HarnessRun bad_crc = testing::run_pico_harness({}, (dir / "bad-crc.uf2").string());
  EXPECT_EQ(bad_crc.status, 1) << bad_crc.output;
  EXPECT_NE(bad_crc.output.find("boot stage 2's CRC-32 is 0x"), std::string::npos) << bad_crc.output;
  std::ofstream(dir / "short.uf2", std::ios::binary).write(uf2.data(), 700);
  const testing::HarnessRun short_file = testing::run_pico_harness({}, (dir / "short.uf2").string());
  EXPECT_EQ(short_file.status, 1) << short_file.output;
  EXPECT_NE(short_file.output.find("short.uf2: 700 bytes is not a whole number of 512-byte UF2 blocks"), std::string::npos)
      << short_file.output;
}

// The bake: `radbake bake scenes/cornell-box.obj --quality draft --target tcp:...` on the
// real image, over its vendor interface: 531 patches, streamed (they do not fit the Pico's arena).
TEST(Rp2040js, BakesTheCornellBoxAtDraftOverBulkBitIdenticallyToTheEmulator) {
  SKIP_WITHOUT_HARNESS();
  const auto dir = fresh_dir("bulk");
  bake::BakeReport emulator, pico_report;
  const std::vector<glm::dvec3> want = bake_on("emulator", dir, "emulator", bake::Quality::draft, std::nullopt, &emulator);
  PicoHarness pico;
  const std::vector<glm::dvec3> got = bake_on(pico.bulk_spec(), dir, "pico", bake::Quality::draft, std::nullopt, &pico_report);
  EXPECT_EQ(pico_report.target.name, "rp2040-pico");
  EXPECT_EQ(pico_report.target.mode, emulator.target.mode);
  EXPECT_EQ(pico_report.solve.shots, emulator.solve.shots);
  EXPECT_EQ(pico_report.solve.stop, "converged");
  expect_same_radiosity(got, want);
}

// Over the HID interface (its reports unframed by the harness, as hidapi's transport does): the
// box at a coarser patch size (43 patches) keeps the test's time to seconds; the draft box over
// bulk above is the one that takes minutes.
TEST(Rp2040js, BakesOverHidBitIdenticallyToTheEmulator) {
  SKIP_WITHOUT_HARNESS();
  const auto dir = fresh_dir("hid");
  bake::BakeReport emulator, pico_report;
  const std::vector<glm::dvec3> want = bake_on("emulator", dir, "emulator", bake::Quality::draft, 280.0, &emulator);
  PicoHarness pico;
  const std::vector<glm::dvec3> got = bake_on(pico.hid_spec(), dir, "pico", bake::Quality::draft, 280.0, &pico_report);
  EXPECT_EQ(pico_report.target.name, "rp2040-pico");
  EXPECT_EQ(pico_report.solve.shots, emulator.solve.shots);
  expect_same_radiosity(got, want);
}

// As on the emulator's USB board (tests/usbredir, HelloReportsTheInterfaceTheRequestCameOn): one
// session serves both interfaces, and HELLO names the one it was asked on, each host starting at
// sequence 1 as `radbake devices` does.
TEST(Rp2040js, OneSessionServesBothInterfacesAndHelloNamesTheOneAskedOn) {
  SKIP_WITHOUT_HARNESS();
  PicoHarness pico;
  std::uint32_t session = 0;
  for (const auto& [hid, expected] :
       {std::pair{false, protocol::LinkKind::usb_bulk}, std::pair{true, protocol::LinkKind::usb_hid},
        std::pair{false, protocol::LinkKind::usb_bulk}}) {
    TcpTransport transport(hid ? pico.hid() : pico.bulk());
    TargetLink link(transport);
    const protocol::HelloReply& hello = link.handshake();
    EXPECT_EQ(hello.link, expected) << (hid ? "over hid" : "over bulk");
    if (session == 0) session = hello.session;
    EXPECT_EQ(hello.session, session) << "one session throughout";
  }
}

// Both of the harness's ports as one transport, writing to and reading from the one in use.
class TwoInterfaces : public Transport {
 public:
  TwoInterfaces(const TcpTarget& bulk, const TcpTarget& hid) : bulk_(bulk), hid_(hid) {}
  bool over_hid = false;
  std::string describe() const override { return over_hid ? hid_.describe() : bulk_.describe(); }
  void write(std::span<const std::uint8_t> bytes) override { current().write(bytes); }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    return current().read(out, timeout);
  }

 private:
  Transport& current() { return over_hid ? static_cast<Transport&>(hid_) : bulk_; }
  TcpTransport bulk_, hid_;
};

// A scene sent over bulk and solved over HID, in one session: the Pico keeps what it holds across
// the switch (the emulator's behaviour), and the solve is the emulator's bit for bit.
TEST(Rp2040js, ASceneSentOverBulkIsSolvedOverHidBitIdenticallyToTheEmulator) {
  SKIP_WITHOUT_HARNESS();
  const QuantisedScene q = quantise(
      cube_room(3, {0.63, 0.06, 0.04, 0.14, 0.45, 0.09, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73, 0.73},
                {0, 0, 0, 0, 0, 0, 0, 0, 0, 12, 12, 12, 0, 0, 0, 0, 0, 0}));
  RemoteSolveOptions options;
  options.tolerance = 1e-3;
  EmulatorTransport emulator;
  TargetLink emulator_link(emulator);
  emulator_link.handshake();
  const FixedSolveResult expected = RemoteScene(emulator_link, q).solve(options);

  PicoHarness pico;
  TwoInterfaces both(pico.bulk(), pico.hid());
  TargetLink link(both);
  const std::uint32_t session = link.handshake().session;
  RemoteScene remote(link, q);  // BEGIN_SCENE, PATCHES and every COLUMN over bulk
  both.over_hid = true;
  const FixedSolveResult got = remote.solve(options);  // SOLVE, STATUS and READ_RESULT over HID
  test_support::expect_identical_solves(got, expected);
  EXPECT_EQ(link.stats().refusals, 0u) << "no request was refused as of another session";
  TargetLink hid_link(both);
  const protocol::HelloReply& hello = hid_link.handshake();
  EXPECT_EQ(hello.session, session);
  EXPECT_EQ(hello.link, protocol::LinkKind::usb_hid);
}

}  // namespace
}  // namespace radbake
