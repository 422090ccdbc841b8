#include "parts_summary.hpp"

#include <set>
#include <sstream>

#include "durations.hpp"
#include "printable.hpp"

namespace sweep::cli {

namespace {

std::string text(const nlohmann::json& part, const char* key) {
    if (!part.contains(key)) return "?";
    return part[key].is_string() ? part[key].get<std::string>() : part[key].dump();
}

double number(const nlohmann::json& part, const char* key) {
    return part.contains(key) && part[key].is_number() ? part[key].get<double>() : 0.0;
}

std::string or_unknown(const nlohmann::json& value) { return value.is_string() ? value.get<std::string>() : "?"; }

}  // namespace

nlohmann::json parts_totals(const nlohmann::json& parts) {
    std::set<std::string> hosts;
    std::string first_start, last_finish;
    double cpu = 0.0, slowest = -1.0;
    std::size_t slowest_k = 0;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const auto& part = parts[k];
        hosts.insert(text(part, "host"));
        const std::string start = text(part, "started_utc"), finish = text(part, "finished_utc");
        // ISO 8601 in UTC: the text order is the time order
        if (start != "?" && (first_start.empty() || start < first_start)) first_start = start;
        if (finish != "?" && finish > last_finish) last_finish = finish;
        const double wall = number(part, "wall_s");
        cpu += wall * std::max(number(part, "threads"), 1.0);
        if (wall > slowest) slowest = wall, slowest_k = k;
    }
    nlohmann::json slowest_part = nullptr;
    if (!parts.empty()) {
        const auto& part = parts[slowest_k];
        slowest_part = {
            {"part", slowest_k}, {"shard", text(part, "shard")}, {"wall_s", std::max(slowest, 0.0)}, {"host", text(part, "host")}};
    }
    return {{"count", parts.size()},
            {"hosts", std::vector<std::string>(hosts.begin(), hosts.end())},
            {"started_utc", first_start.empty() ? nlohmann::json(nullptr) : nlohmann::json(first_start)},
            {"finished_utc", last_finish.empty() ? nlohmann::json(nullptr) : nlohmann::json(last_finish)},
            {"cpu_s", cpu},
            {"slowest", slowest_part}};
}

std::string parts_text(const nlohmann::json& totals) {
    const auto count = totals["count"].get<std::size_t>();
    const auto& hosts = totals["hosts"];
    std::ostringstream out;
    out << count << (count == 1 ? " part on " : " parts on ") << hosts.size() << (hosts.size() == 1 ? " host (" : " hosts (");
    for (std::size_t shown = 0; shown < hosts.size(); ++shown) {
        if (shown == 8) {
            out << ", ...";
            break;
        }
        out << (shown ? ", " : "") << printable(hosts[shown].get<std::string>());
    }
    out << "), " << or_unknown(totals["started_utc"]) << " .. " << or_unknown(totals["finished_utc"]);
    out << "; total CPU " << human_duration(totals["cpu_s"].get<double>()) << " (wall x threads)";
    if (const auto& s = totals["slowest"]; !s.is_null()) {
        out << "; slowest part " << s["part"].get<std::size_t>() << " (shard " << printable(s["shard"].get<std::string>()) << ") "
            << human_duration(s["wall_s"].get<double>()) << " on " << printable(s["host"].get<std::string>());
    }
    return out.str();
}

}  // namespace sweep::cli
