#include "durations.hpp"

#include <cmath>
#include <cstdio>

namespace sweep::cli {

std::string human_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    char text[48];
    if (seconds < 0.05) {  // "0.0 s" would say nothing of a run of a few milliseconds
        std::snprintf(text, sizeof text, "%.2g ms", seconds * 1e3);
        return text;
    }
    if (seconds < 10) {
        std::snprintf(text, sizeof text, "%.1f s", seconds);
        return text;
    }
    const auto s = static_cast<long long>(std::llround(seconds));
    if (s < 60) std::snprintf(text, sizeof text, "%lld s", s);
    else if (s < 3600) std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
    else if (s < 86400) std::snprintf(text, sizeof text, "%lld h %02lld min", s / 3600, s % 3600 / 60);
    else std::snprintf(text, sizeof text, "%lld d %02lld h", s / 86400, s % 86400 / 3600);
    return text;
}

}  // namespace sweep::cli
