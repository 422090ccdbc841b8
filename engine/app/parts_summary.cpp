#include "parts_summary.hpp"

#include <iomanip>
#include <set>
#include <sstream>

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

std::string seconds(double s) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(s < 100 ? 2 : 0) << s << " s";
    return out.str();
}

}  // namespace

std::string parts_summary(const nlohmann::json& parts) {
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
    std::ostringstream out;
    out << parts.size() << " on " << hosts.size() << (hosts.size() == 1 ? " host (" : " hosts (");
    std::size_t shown = 0;
    for (const auto& host : hosts) {
        if (shown == 8) {
            out << ", ...";
            break;
        }
        out << (shown++ ? ", " : "") << printable(host);
    }
    out << "), " << (first_start.empty() ? "?" : first_start) << " .. " << (last_finish.empty() ? "?" : last_finish);
    out << "; total CPU " << seconds(cpu) << " (wall x threads)";
    if (!parts.empty()) {
        const auto& part = parts[slowest_k];
        out << "; slowest part " << slowest_k << " (shard " << printable(text(part, "shard")) << ") " << seconds(std::max(slowest, 0.0))
            << " on " << printable(text(part, "host"));
    }
    return out.str();
}

}  // namespace sweep::cli
