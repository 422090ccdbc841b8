// The diff of a stored answer file against the current outputs, value by value, bit for bit.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "answer_file.hpp"

namespace golden {

struct Difference {
    int line = 0;          // in the stored file (0: the stored file has no such line)
    std::string case_name;
    std::string what;      // "outcome", "message", an output name, "series NAME[k]", "case", ...
    std::string stored;    // the stored text ("" when missing)
    std::string current;   // the current text ("" when missing)
};

// Two values are the same when their bits are (so -0 differs from +0), or both are NaN.
bool same_value(double stored, double current);

// Every difference: a missing or extra case, outcome, message, output or series; a changed value
// (per series only the first changed value, with how many changed); a changed length or digest.
std::vector<Difference> compare(const AnswerFile& stored, const AnswerFile& current);

// The first `max_shown` differences, one per line:
//   FILE:LINE: case NAME: WHAT: stored S, current C
// then how many there are in total.
std::string report(const std::string& file, const std::vector<Difference>& differences, std::size_t max_shown = 20);

}  // namespace golden
