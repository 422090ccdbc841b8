// `sweep info` of a merged file: what its parts' provenance (/provenance/parts) adds up to.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sweep::cli {

// "4 on 2 hosts (a, b), 2026-... .. 2026-...; total CPU 12.5 s (wall x threads); slowest part 3
// (shard 3/4) 4.1 s on b": the hosts, the span, the CPU they took and the part that took longest.
std::string parts_summary(const nlohmann::json& parts);

}  // namespace sweep::cli
