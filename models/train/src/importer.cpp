// READEM's card deck (MAIN0 card 1, READEM card 2 and the per-car arrays) into a study JSON.
#include "models/train/importer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <map>

#include "models/common/fortran_cards.hpp"
#include "models/train/car_fields.hpp"
#include "models/train/declarations.hpp"
#include "models/train/input.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::train {
namespace {

namespace fortran = sweep::models::fortran;


class CardReader {
public:
    CardReader(std::istream& in, std::string file) : deck_(slurp(in), std::move(file)) {}

    // The next card (a missing card is an error naming what was expected).
    const std::string& next(const std::string& what) {
        if (deck_.exhausted()) deck_.fail_at(deck_.line() + 1, "missing card: expected " + what);
        const std::string& card = deck_.next();
        if (card.find('\t') != std::string::npos) fail("tab character in a card image (use spaces)");
        return card;
    }

    [[noreturn]] void fail(const std::string& message) const { deck_.fail(message); }

    // Field `k` (0-based) of width `width`: the text, blanks at both ends kept for the checks.
    static std::string field(const std::string& card, std::size_t k, std::size_t width) {
        std::string f(fortran::field(card, static_cast<int>(k * width + 1), static_cast<int>(width)));
        f.resize(width, ' ');
        return f;
    }

private:
    static std::string slurp(std::istream& in) {
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    fortran::CardDeck deck_;
};

std::string describe_field(const std::string& what, std::size_t k, std::size_t width) {
    return what + " (field " + std::to_string(k + 1) + ", columns " + std::to_string(k * width + 1) + "-" +
           std::to_string((k + 1) * width) + ")";
}

// Trims and checks that no blank would be read as a zero digit.
std::string significant(const std::string& raw, bool has_point_allowed, const CardReader& reader,
                        const std::string& where) {
    const auto first = raw.find_first_not_of(' ');
    if (first == std::string::npos) return "";
    const auto last = raw.find_last_not_of(' ');
    std::string text = raw.substr(first, last - first + 1);
    if (text.find(' ') != std::string::npos) {
        reader.fail(where + ": blank inside the number \"" + text +
                    "\" (FORTRAN IV would read it as a zero digit)");
    }
    const bool point = text.find('.') != std::string::npos;
    const bool exponent = text.find_first_of("EeDd") != std::string::npos;
    if (last + 1 < raw.size() && !(has_point_allowed && (point || exponent))) {
        reader.fail(where + ": \"" + text + "\" is not right-justified (FORTRAN IV would read the trailing "
                    "blanks as zero digits)");
    }
    return text;
}

int read_i5(const std::string& card, std::size_t k, const CardReader& reader, const std::string& what) {
    const std::string where = describe_field(what, k, 5);
    const std::string text = significant(CardReader::field(card, k, 5), false, reader, where);
    const auto value = fortran::read_integer(text, fortran::Blanks::rejected);
    if (!value) reader.fail(where + ": expected an integer (I5), got \"" + text + "\"");
    return static_cast<int>(*value);
}

double read_f10(const std::string& card, std::size_t k, const CardReader& reader, const std::string& what) {
    const std::string where = describe_field(what, k, 10);
    const std::string text = significant(CardReader::field(card, k, 10), true, reader, where);
    const auto value = fortran::read_real(text, 0, fortran::Blanks::rejected);
    if (!value || !std::isfinite(*value)) reader.fail(where + ": expected a number (F10.0), got \"" + text + "\"");
    return *value;
}

// A value held to the range `sweep models train` declares for `pattern` ("consist[].weight_kips"),
// on the card just read: "W(3) = -85.5 out of range for "consist[2].weight_kips" (expected ...)".
void check_range(const CardReader& reader, const std::string& name, double value, const std::string& pattern,
                 const std::string& path) {
    if (auto why = declare::out_of_range(declare::declaration(declared_parameters(), pattern), value, name, path))
        reader.fail(*why);
}

std::vector<std::string> array_names(int ijk) {
    std::vector<std::string> names = {"W",  "WL",  "WT", "C",  "B",  "H",  "E",   "RMI", "UK",  "DK",
                                      "HL", "DST", "HCS", "TVK", "BK", "TST", "TF", "CVK", "CVF", "VCS"};
    if (ijk == 2 || ijk == 4) {
        names.push_back("RLK");
        names.push_back("RLF");
    }
    if (ijk == 3 || ijk == 4) {
        names.push_back("THK");
        names.push_back("THF");
    }
    return names;
}

}  // namespace

Deck parse_deck(std::istream& in, const std::string& file) {
    CardReader reader(in, file);
    Deck deck;
    const std::string card1 = reader.next("card 1 (6I5: NC IM IC IJK IT IPLOT)");
    int* ints[] = {&deck.nc, &deck.im, &deck.ic, &deck.ijk, &deck.it, &deck.iplot};
    const char* int_names[] = {"NC", "IM", "IC", "IJK", "IT", "IPLOT"};
    for (std::size_t k = 0; k < 6; ++k) *ints[k] = read_i5(card1, k, reader, int_names[k]);
    if (deck.nc < 2) reader.fail("NC = " + std::to_string(deck.nc) + ": expected at least 2 cars");
    const double lowest_im = *declare::declaration(declared_parameters(), "impacted_car").minimum;  // 2: car 1 moves
    if (deck.im < lowest_im || deck.im > deck.nc) {
        reader.fail("IM = " + std::to_string(deck.im) + ": expected the first impacted car in [" + format_number(lowest_im) + ", " +
                    std::to_string(deck.nc) + "]");
    }
    if (deck.ijk < 1 || deck.ijk > 4) reader.fail("IJK = " + std::to_string(deck.ijk) + ": expected 1, 2, 3 or 4");
    if (deck.it < 1 || deck.it > 2) reader.fail("IT = " + std::to_string(deck.it) + ": expected 1 or 2");

    const std::string card2 = reader.next("card 2 (8F10.0: SPEED PRMT(1..4) ST1 ST2)");
    double* reals[] = {&deck.speed_mph, &deck.prmt[0], &deck.prmt[1], &deck.prmt[2], &deck.prmt[3], &deck.st1, &deck.st2};
    const char* real_names[] = {"SPEED", "PRMT(1)", "PRMT(2)", "PRMT(3)", "PRMT(4)", "ST1", "ST2"};
    for (std::size_t k = 0; k < 7; ++k) *reals[k] = read_f10(card2, k, reader, real_names[k]);
    // Every value is held to the range the model declares for it, on the card it was read from.
    check_range(reader, "SPEED", deck.speed_mph, "impact_speed_mph", "impact_speed_mph");
    if (!(deck.prmt[1] > deck.prmt[0])) {
        reader.fail("PRMT(2) = " + format_number(deck.prmt[1]) + " out of range for \"integration.t_end_s\" (expected a "
                    "number > PRMT(1) = " + format_number(deck.prmt[0]) + " s)");
    }
    check_range(reader, "PRMT(3)", deck.prmt[2], "integration.step_s", "integration.step_s");
    check_range(reader, "PRMT(4)", deck.prmt[3], "integration.accuracy", "integration.accuracy");
    check_range(reader, "ST1", deck.st1, "integration.print_step_s", "integration.print_step_s");

    deck.names = array_names(deck.ijk);
    const TruckFriction friction = deck.it == 2 ? TruckFriction::viscous : TruckFriction::coulomb;
    for (const auto& name : deck.names) {
        const CarField* field = &truck_friction_field(friction);
        for (const auto& f : car_fields()) {
            if (f.fortran == name && f.fortran != "TF") field = &f;
        }
        std::vector<double> values;
        const auto nc = static_cast<std::size_t>(deck.nc);
        while (values.size() < nc) {
            const std::string card = reader.next("the " + name + " card (8F10.0, " + std::to_string(deck.nc) +
                                                 " values)");
            for (std::size_t k = 0; k < 8 && values.size() < nc; ++k) {
                const std::string car = std::to_string(values.size() + 1);
                values.push_back(read_f10(card, k, reader, name + "(" + car + ")"));
                check_range(reader, name + "(" + car + ")", values.back(), "consist[]." + std::string(field->key),
                            "consist[" + std::to_string(values.size() - 1) + "]." + std::string(field->key));
            }
        }
        deck.arrays.push_back(std::move(values));
    }
    return deck;
}

nlohmann::json deck_study(const Deck& deck, const std::string& name) {
    using nlohmann::json;
    const TruckFriction friction = deck.it == 2 ? TruckFriction::viscous : TruckFriction::coulomb;
    const std::string tf_key(truck_friction_field(friction).key);
    std::map<std::string, std::string> key_of;  // FORTRAN name -> JSON key
    for (const auto& f : car_fields()) {
        if (f.fortran == "TF") continue;
        key_of[std::string(f.fortran)] = std::string(f.key);
    }
    key_of["TF"] = tf_key;

    json car_types = json::object();
    json consist = json::array();
    std::vector<json> seen;
    std::vector<std::string> seen_names;
    for (int i = 0; i < deck.nc; ++i) {
        json car = json::object();
        for (std::size_t k = 0; k < deck.names.size(); ++k) {
            car[key_of[deck.names[k]]] = deck.arrays[k][static_cast<std::size_t>(i)];
        }
        const auto it = std::find(seen.begin(), seen.end(), car);
        if (it != seen.end()) {
            consist.push_back(seen_names[static_cast<std::size_t>(it - seen.begin())]);
            continue;
        }
        const std::string type = "deck-car-" + std::to_string(i + 1);
        seen.push_back(car);
        seen_names.push_back(type);
        car_types[type] = car;
        consist.push_back(type);
    }
    json base = {
        {"car_types", car_types},
        {"consist", consist},
        {"impact_speed_mph", deck.speed_mph},
        {"impacted_car", deck.im},
        {"options",
         {{"degrees_of_freedom", dof_choices()[static_cast<std::size_t>(deck.ijk - 1)]},
          {"truck_friction", truck_friction_choices()[static_cast<std::size_t>(deck.it - 1)]},
          {"impacted_end_coupled", deck.ic > 0}}},
        {"integration",
         {{"t_start_s", deck.prmt[0]},
          {"t_end_s", deck.prmt[1]},
          {"step_s", deck.prmt[2]},
          {"accuracy", deck.prmt[3]},
          {"print_step_s", deck.st1}}},
    };
    return json{{"name", name},
                {"model", "train"},
                {"description", "imported from the train-deck " + name + " (IPLOT and the plot step ST2 = " +
                                    std::to_string(deck.st2) + " s are not used)"},
                {"base", base},
                {"axes", json::array()}};
}

nlohmann::json import_deck(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw FileInputError(file.string(), "", "cannot open the deck");
    const Deck deck = parse_deck(in, file.string());
    return deck_study(deck, file.stem().string());
}

}  // namespace sweep::models::train
