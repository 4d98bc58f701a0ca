// report.json's "link": what one solve cost on the wire, as the difference of the link's counters
// before and after it (a kept target's link counts every bake it served).
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "target/target_link.h"

namespace radbake::bake {

struct LinkReport {
  std::uint64_t bytes_sent = 0;
  std::map<std::string, std::uint64_t> bytes_sent_by_request;  // request name → bytes, those that sent any
  std::uint64_t bytes_received = 0;
  std::uint64_t frames_sent = 0, frames_received = 0;
  std::uint64_t retransmits = 0, timeouts = 0;
};
// Its fields are report.json's keys: one list for writing and reading back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LinkReport, bytes_sent, bytes_sent_by_request, bytes_received, frames_sent, frames_received,
                                   retransmits, timeouts)

LinkReport link_report(const LinkStats& before, const LinkStats& after);

}  // namespace radbake::bake
