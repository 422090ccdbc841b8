// `sweep import train-deck FILE`: the card-image input deck of §5.1 read into a study.
//
//   card 1       6I5     NC IM IC IJK IT IPLOT
//   card 2       8F10.0  SPEED PRMT(1) PRMT(2) PRMT(3) PRMT(4) ST1 ST2
//   then one array per card (8F10.0, NC values, continued on further cards when NC > 8), in READEM's
//   order W WL WT C B H E RMI UK DK HL DST HCS TVK BK TST TF CVK CVF VCS, then RLK RLF (IJK = 2, 4)
//   and THK THF (IJK = 3, 4).
//
// Fields are read as the IBM FORTRAN IV card reader would, except that a field whose value would
// depend on blanks being read as zeros (a number without a decimal point followed by blanks, or a
// blank inside a number) is rejected instead of being silently scaled.
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep::models::train {

struct Deck {
    int nc = 0, im = 0, ic = 0, ijk = 0, it = 0, iplot = 0;
    double speed_mph = 0;
    double prmt[4] = {0, 0, 0, 0};
    double st1 = 0, st2 = 0;
    std::vector<std::string> names;            // the arrays read, in order ("W", "WL", ...)
    std::vector<std::vector<double>> arrays;   // arrays[k][car]
};

// Throws sweep::FileInputError(file, "line N", message) on a bad deck.
Deck parse_deck(std::istream& in, const std::string& file);

// The study for a deck: model "train", base = the deck's run, no axes (one run).
nlohmann::json deck_study(const Deck& deck, const std::string& name);

// parse_deck + deck_study on a file (the importer's read function).
nlohmann::json import_deck(const std::filesystem::path& file);

}  // namespace sweep::models::train
