// The answer files' cases: the reference decks and example studies already in the repository.
#include "cases.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include "sweep/error.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace golden {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// `text` broken into lines of at most 100 characters at spaces.
std::vector<std::string> wrapped(const std::string& text) {
    std::vector<std::string> lines(1);
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!lines.back().empty() && lines.back().size() + 1 + word.size() > 100) lines.emplace_back();
        lines.back() += (lines.back().empty() ? "" : " ") + word;
        start = end + 1;
    }
    return lines;
}

std::vector<std::string> common_header(const std::string& what, const sweep::Model& model) {
    std::vector<std::string> h = wrapped(what);
    for (const char* line : {"Written by the golden test (scripts/golden --update; tests/golden/README.md). Do not edit by hand:",
                             "a commit that changes this file says so and why.",
                             "Values: shortest decimals that read back to the same double; a 'digest' line is a series' length",
                             "and the FNV-1a 64 hash of its values' bits."})
        h.emplace_back(line);
    h.insert(h.begin() + static_cast<std::ptrdiff_t>(h.size() - 4), "model " + std::string(model.name()) + " " + std::string(model.version()));
    return h;
}

// The run of a legacy deck, through the model's own importer and the engine's study reader (a deck
// may import as a one-case axis, e.g. DYMOL's title).
json imported_input(const sweep::Model& model, const std::string& importer, const fs::path& deck) {
    for (const sweep::Importer& i : model.importers())
        if (i.name == importer) {
            const sweep::Study study = sweep::parse_study(i.read(deck).dump(), deck);
            const sweep::RunPlan plan = sweep::validate_study(study, model);
            if (plan.run_count() != 1)
                throw std::runtime_error(deck.string() + ": imported as " + std::to_string(plan.run_count()) + " runs; expected one");
            return plan.input(0);
        }
    throw std::runtime_error("model " + std::string(model.name()) + " has no importer " + importer);
}

// "param=value ..." for each axis; a cases axis as "column=index (label)".
std::string point_name(const sweep::RunPlan& plan, std::uint64_t run_id) {
    std::string name;
    const auto idx = plan.indices(run_id);
    for (std::size_t a = 0; a < plan.axes().size(); ++a) {
        const sweep::Axis& axis = plan.axes()[a];
        if (!name.empty()) name += ' ';
        if (axis.kind == sweep::Axis::Kind::cases) {
            name += axis.case_column + "=" + std::to_string(idx[a]);
            if (idx[a] < axis.case_labels.size()) name += " (" + axis.case_labels[idx[a]] + ")";
            continue;
        }
        for (std::size_t p = 0; p < axis.params.size(); ++p)
            name += (p ? " " : "") + axis.params[p].path.text() + "=" + axis.params[p].values[idx[a]].dump();
    }
    return name;
}

// Every run of an example study, its histories kept whole where `full(input)` says so.
template <class Full>
std::vector<Case> study_cases(const sweep::Model& model, const fs::path& study_file, const json& options, Full full) {
    const sweep::Study study = sweep::load_study(study_file);
    const sweep::RunPlan plan = sweep::validate_study(study, model);
    std::vector<Case> cases;
    for (std::uint64_t id = 0; id < plan.run_count(); ++id) {
        json input = plan.input(id);
        if (!options.is_null()) input["options"].update(options);
        const bool whole = full(input);
        cases.push_back({"run " + std::to_string(id) + ": " + point_name(plan, id), std::move(input),
                         whole ? Histories::full : Histories::digest});
    }
    return cases;
}

AnswerSet train_figure8_deck(const sweep::Model& model, const fs::path& src) {
    AnswerSet s{"train-figure8-deck", "train",
                common_header("The sample problem of FRA/ORD-76/278 Sec. 5.4 (Figure 8 deck, tests/data/train/"
                              "figure8_deck.dat, read by the train-deck importer), with every history.", model),
                {}};
    s.cases.push_back({"figure8_deck", imported_input(model, "train-deck", src / "tests/data/train/figure8_deck.dat"),
                       Histories::full});
    return s;
}

AnswerSet train_impact_speed_consist(const sweep::Model& model, const fs::path& src) {
    AnswerSet s{"train-impact-speed-consist", "train",
                common_header("Every run of configs/train-impact-speed-consist.json (2-14 mph x 4 consists x IC = 0, 1;"
                              " 0.8 s). Histories whole for 14 mph, 1 loaded tank -> empty box, both IC; digests"
                              " for the rest.", model),
                {}};
    s.cases = study_cases(model, src / "configs/train-impact-speed-consist.json", json(), [](const json& in) {
        return in.at("impact_speed_mph").get<double>() == 14.0 && in.at("consist").size() == 2 &&
               in.at("impacted_car") == 2 && in.at("consist").at(1) == "box-empty";
    });
    return s;
}

AnswerSet dymol_reference_decks(const sweep::Model& model, const fs::path& src) {
    AnswerSet s{"dymol-reference-decks", "dymol",
                common_header("The two DYMOL reference decks (tests/data/dymol/*_deck.dat, read by the dymol-deck"
                              " importer), with every history.", model),
                {}};
    for (const char* deck : {"crossing_30mph", "bumps_20mph"})
        s.cases.push_back({deck, imported_input(model, "dymol-deck", src / "tests/data/dymol" / (std::string(deck) + "_deck.dat")),
                           Histories::full});
    return s;
}

// The crossings whose histories are kept whole (the rest as digests): a mid mound (the README's
// example), the tallest and steepest mound, the deepest and steepest ditch and a shallow ditch.
bool representative_crossing(const json& input) {
    using Point = std::tuple<double, double, double>;
    static const std::set<Point> kept = {{15.75, 142.0, 29.88}, {33.46, 112.0, 5.88}, {33.46, 248.0, 141.6},
                                         {3.15, 196.0, 29.88}};
    const json& o = input.at("obstacle");
    return kept.count({o.at("height_in").get<double>(), o.at("approach_angle_deg").get<double>(),
                       o.at("width_in").get<double>()}) > 0;
}

AnswerSet obstacle_table(const sweep::Model& model, const fs::path& src, const std::string& vehicle,
                         const std::string& tolerance) {
    const std::string study = "configs/nrmm-table-" + vehicle + ".json";
    AnswerSet s{"obstacle-" + vehicle + "-" + tolerance, "obstacle",
                common_header("The 72 obstacles of " + study + " with options.tolerance = " + tolerance +
                              ". Histories whole for 15.75/142/29.88, 33.46/112/5.88, 33.46/248/141.6 and"
                              " 3.15/196/29.88 (height in, approach deg, width in); digests for the rest.", model),
                {}};
    s.cases = study_cases(model, src / study, json{{"tolerance", tolerance}}, representative_crossing);
    return s;
}

std::string column_name(const sweep::OutputDecl& decl, std::int32_t index) {
    if (!decl.indexed) return decl.name;
    std::string name = decl.name;
    const std::size_t at = name.find("{i}");
    if (at == std::string::npos) return name + "_" + std::to_string(index);
    return name.replace(at, 3, std::to_string(index));
}

}  // namespace

const std::vector<std::string>& answer_set_stems() {
    static const std::vector<std::string> stems = {
        "train-figure8-deck",   "train-impact-speed-consist", "dymol-reference-decks", "obstacle-m151-legacy",
        "obstacle-m151-tight",  "obstacle-m60a1-legacy",      "obstacle-m60a1-tight"};
    return stems;
}

AnswerSet answer_set(const std::string& stem, const sweep::Model& model, const fs::path& source_dir) {
    if (stem == "train-figure8-deck") return train_figure8_deck(model, source_dir);
    if (stem == "train-impact-speed-consist") return train_impact_speed_consist(model, source_dir);
    if (stem == "dymol-reference-decks") return dymol_reference_decks(model, source_dir);
    for (const char* vehicle : {"m151", "m60a1"})
        for (const char* tolerance : {"legacy", "tight"})
            if (stem == std::string("obstacle-") + vehicle + "-" + tolerance)
                return obstacle_table(model, source_dir, vehicle, tolerance);
    throw std::runtime_error("no answer set named " + stem);
}

sweep::RunResult run_like_the_engine(const sweep::Model& model, const json& input, bool want_series) {
    sweep::RunContext context;
    context.want_series = want_series;
    sweep::RunResult result;
    try {
        result = model.run(input, context);
    } catch (const sweep::InputError& e) {
        result = {};
        result.fail(sweep::Outcome::invalid_input, e.what());
    } catch (const std::exception& e) {
        result = {};
        result.fail(sweep::Outcome::error, e.what());
    }
    return result;
}

Record record_of(const sweep::Model& model, const sweep::RunResult& result, const std::string& name, Histories histories) {
    Record r;
    r.name = name;
    // a flagged run's code stands beside its outcome: a change of flag shows as a change of outcome
    r.outcome = result.flagged() ? "flagged " + result.flag_code : std::string(sweep::to_string(result.outcome));
    r.message = result.message;
    std::set<std::string> seen;
    for (const sweep::ScalarValue& v : result.scalars) {
        std::string column = column_name(model.outputs().at(v.output), v.index);
        if (!seen.insert(column).second) throw std::logic_error(name + ": output " + column + " set twice");
        r.scalars.push_back({std::move(column), v.value, 0});
    }
    for (const sweep::SeriesValue& v : result.series) {
        std::string series = model.series().at(v.series).name;
        if (!seen.insert("series " + series).second) throw std::logic_error(name + ": series " + series + " set twice");
        r.series.push_back(histories == Histories::full ? full_series(std::move(series), v.values)
                                                        : digest_series(std::move(series), v.values));
    }
    return r;
}

}  // namespace golden
