// The RP2040's USB controller (RP2040 datasheet 4.1): its registers, its dual-port RAM's layout in
// device mode, and the NVIC bits of its interrupt, as block bases and offsets; only its driver
// (dcd_rp2040.cpp) uses them. Like every APB/AHB block it has atomic aliases: +0x2000 sets the
// written bits, +0x3000 clears them (datasheet 2.1.2).
#pragma once

#include <stdint.h>

namespace radbake::fw::usb::rp2040 {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }
inline constexpr uint32_t kAliasSet = 0x2000, kAliasClear = 0x3000;

// The USB controller (4.1): registers and its 4 KiB dual-port RAM.
inline constexpr uint32_t kUsbRegs = 0x50110000u, kUsbDpram = 0x50100000u, kUsbDpramBytes = 4096;
inline constexpr uint32_t kUsbAddrEndp = 0x00, kUsbMainCtrl = 0x40, kUsbSieCtrl = 0x4C, kUsbSieStatus = 0x50,
                          kUsbBuffStatus = 0x58, kUsbEpStallArm = 0x68, kUsbMuxing = 0x74, kUsbPwr = 0x78, kUsbInte = 0x90,
                          kUsbInts = 0x98;
inline constexpr uint32_t kMainCtrlControllerEn = 1u << 0;
inline constexpr uint32_t kSieCtrlPullupEn = 1u << 16, kSieCtrlEp0Int1Buf = 1u << 29;
inline constexpr uint32_t kSieStatusSetupRec = 1u << 17, kSieStatusBusReset = 1u << 19;
inline constexpr uint32_t kMuxingToPhy = 1u << 0, kMuxingSoftCon = 1u << 3;
inline constexpr uint32_t kPwrVbusDetect = 1u << 2, kPwrVbusDetectOverrideEn = 1u << 3;
inline constexpr uint32_t kIntBuffStatus = 1u << 4, kIntBusReset = 1u << 12, kIntSetupReq = 1u << 16;
inline constexpr uint32_t kUsbIrq = 5;

// DPRAM layout (datasheet 4.1, device mode): the SETUP packet at 0; endpoint control words for
// EP1..15 (IN, OUT) from 0x08; buffer control words for EP0..15 (IN, OUT) from 0x80; EP0's
// buffer at 0x100 (0x140, its second, unused single-buffered); from 0x180 the data endpoints'
// buffers, 64-byte aligned.
inline constexpr uint32_t kDpramSetup = 0x000, kDpramEpCtrl = 0x008, kDpramBufCtrl = 0x080, kDpramEp0Buffer = 0x100,
                          kDpramFirstFree = 0x180;
inline constexpr uint32_t kEpCtrlEnable = 1u << 31, kEpCtrlIntPerBuffer = 1u << 29, kEpCtrlTypeShift = 26;
inline constexpr uint32_t kBufFull = 1u << 15, kBufData1 = 1u << 13, kBufStall = 1u << 11, kBufAvailable = 1u << 10,
                          kBufLengthMask = 0x3FFu;

// The Cortex-M0+ system control space: the USB interrupt's enable and pending bits.
inline constexpr uint32_t kNvicIser = 0xE000E100u, kNvicIcpr = 0xE000E280u;

}  // namespace radbake::fw::usb::rp2040
