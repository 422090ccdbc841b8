// `sweep info` of a merged file: what its parts' provenance (/provenance/parts) adds up to.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sweep::cli {

// {"count", "hosts": [...], "started_utc", "finished_utc", "cpu_s", "slowest": {"part", "shard",
// "wall_s", "host"}}: the hosts, the span (null when no part says), the CPU the parts took (wall x
// threads) and the part that took longest (null without parts).
nlohmann::json parts_totals(const nlohmann::json& parts);

// "4 parts on 2 hosts (a, b), 2026-... .. 2026-...; total CPU 12 s (wall x threads); slowest part 3
// (shard 3/4) 4.1 s on b", from parts_totals.
std::string parts_text(const nlohmann::json& totals);

}  // namespace sweep::cli
