// "did you mean ...?" for a mistyped subcommand or option: the closest known name by edit distance,
// if it is close enough to be the one meant.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sweep::cli {

// Levenshtein distance (insert, delete, substitute, and swap of two neighbours, each 1).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest `typed`, if within max(2, |typed| / 3) edits; ties go to the first listed.
std::optional<std::string> closest_name(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace sweep::cli
