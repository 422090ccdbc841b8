#include "progress.hpp"

#include <cmath>

#include "durations.hpp"
#include <unistd.h>

namespace sweep::cli {

ProgressPrinter::ProgressPrinter(bool quiet, std::FILE* stream)
    : quiet_(quiet), tty_(isatty(fileno(stream)) != 0), stream_(stream) {
    last_print_s_ = tty_ ? -1.0 : 0.0;
}

std::string ProgressPrinter::line(const Progress& p) const {
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.done) / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "%llu/%llu runs (%.0f %%), %llu failed, %.1f runs/s, ETA %s",
                  static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total),
                  p.total ? 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total) : 100.0,
                  static_cast<unsigned long long>(p.failed), rate, human_duration(eta).c_str());
    return buffer;
}

void ProgressPrinter::update(const Progress& p) {
    // A study done within a second needs no progress: its summary line says it all.
    if (quiet_ || p.total == 0 || p.elapsed_s < silent_first_s) return;
    if (tty_) {
        // at most ~10 redraws a second: never a measurable cost
        if (p.done != p.total && p.elapsed_s - last_print_s_ < 0.1) return;
        last_print_s_ = p.elapsed_s;
        std::fprintf(stream_, "\r\033[K%s", line(p).c_str());
        std::fflush(stream_);
        printed_ = true;
        return;
    }
    const bool decile = p.done * 10 >= next_decile_ * p.total;
    const bool timed = p.elapsed_s - last_print_s_ >= 30.0;
    if (!decile && !timed) return;
    while (next_decile_ <= 10 && p.done * 10 >= next_decile_ * p.total) ++next_decile_;
    last_print_s_ = p.elapsed_s;
    std::fprintf(stream_, "sweep: %s\n", line(p).c_str());
    std::fflush(stream_);
}

void ProgressPrinter::finish() {
    if (tty_ && printed_ && !quiet_) std::fprintf(stream_, "\n");
}

}  // namespace sweep::cli
