// `sweep import dymol-deck FILE`: the manual's card-image input (cards 1-29, "INPUT DESCRIPTION")
// read into a study. A deck may hold several cases one after another (the main program loops back
// to card 1); each becomes one run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep::models::dymol {

// One case of a deck as a model input (JSON), with notes on what the reader interpreted.
struct DeckCase {
    nlohmann::json input;
    std::vector<std::string> notes;
};

// Throws FileInputError(file, "line N", message) on a malformed deck.
std::vector<DeckCase> read_deck(const std::string& text, const std::string& file_name);

// The study: model "dymol", name from the file stem, base = the first case, one `cases` axis with
// one entry per case (later cases replace every field of the first; fields they lack are null).
nlohmann::json deck_study(const std::filesystem::path& file);

}  // namespace sweep::models::dymol
