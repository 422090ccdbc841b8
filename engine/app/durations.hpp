// Durations for people: "12 ms", "0.8 s", "45 s", "3 min 07 s", "2 h 03 min", "3 d 04 h".
#pragma once

#include <string>

namespace sweep::cli {

std::string human_duration(double seconds);

}  // namespace sweep::cli
