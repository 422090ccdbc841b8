// Progress reporting: one updating line on a terminal, a line about every 10 % (or 30 s) otherwise;
// nothing during the first second.
#pragma once

#include <cstdio>
#include <string>

#include "sweep/runner.hpp"

namespace sweep::cli {

class ProgressPrinter {
public:
    ProgressPrinter(bool quiet, std::FILE* stream);
    void update(const Progress& progress);
    void finish();

    static constexpr double silent_first_s = 1.0;

private:
    std::string line(const Progress& progress) const;

    bool quiet_;
    bool tty_;
    std::FILE* stream_;
    double last_print_s_ = -1.0;
    std::uint64_t next_decile_ = 1;
    bool printed_ = false;
};

}  // namespace sweep::cli
