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
  nlohmann::json to_json() const;
};

LinkReport link_report(const LinkStats& before, const LinkStats& after);

}  // namespace radbake::bake
