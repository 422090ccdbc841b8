// The one narrow interface between the engine and a physics model.
//
// A model declares what it reads (parameters), what it writes (scalar outputs and optional series)
// and offers a const, re-entrant run(). The engine validates studies against the declarations,
// expands runs, calls run() from many threads at once and stores what comes back; it knows nothing
// else about the model. The model turns its JSON input into typed structs in one place (see
// sweep/input.hpp) so the physics never sees JSON.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep {

using json = nlohmann::json;

enum class ValueType { number, integer, boolean, string, object, array, any };

// One input parameter. `path` is dotted, with "[]" for "any element of an array":
//   "obstacle.height_in", "cars[].weight_kips", "vehicle.supports[].x_in".
// A declaration of type object/array/any whose children are not declared accepts any content
// below it (the model's own check() then validates it).
struct ParameterDecl {
    std::string path;
    ValueType type = ValueType::number;
    std::string unit;              // "in", "deg", "mph", "kips", "lb/in", "1" (dimensionless), "" (non-numeric)
    json default_value;            // null: required, or no single default (e.g. a whole vehicle)
    std::optional<double> minimum; // inclusive bounds for numbers and integers
    std::optional<double> maximum;
    std::string description;
    std::vector<std::string> choices;  // allowed values for strings (empty: any)
    bool minimum_exclusive = false;    // "> minimum" rather than ">= minimum"
    bool maximum_exclusive = false;
    // The range the model's report was written for (its examples and text). A value outside it is
    // accepted with a warning (an error under --strict) naming `usual_hint`, e.g. the likely slip
    // "angles are in degrees (90-270 for OBS78B obstacles)".
    std::optional<double> usual_minimum;
    std::optional<double> usual_maximum;
    std::string usual_hint;
    // A string naming a file the run reads: the engine hashes every such file of a study into its
    // identity (a resume or merge refuses when one changed). Relative names are relative to the
    // study file's folder, as a $ref is: the engine sets the sibling key `file_base_dir` of the same
    // object in each run's input to that folder (a relative one given: to it below that folder), or
    // without such a key rewrites a relative name itself; the model opens the file as its input
    // says (a relative name from `file_base_dir` when present).
    bool is_file = false;
    std::string file_base_dir;
};

// One scalar output column. With `indexed`, the name holds "{i}" and the model emits one column per
// index (1-based, as in the reports), e.g. "coupler_{i}_peak_buff_force_kips" for every coupler:
// the number of couplers may differ from run to run; runs without index i store no value there.
// `type` is number (a double; no value: NaN) or integer (a count, a code, a position: an int64
// column whose cells without a value hold its `missing_value` attribute, INT64_MIN). The model
// still sets a double; an integer output's value must be a whole number (else the run fails).
struct OutputDecl {
    std::string name;
    std::string unit;
    std::string description;
    bool indexed = false;
    // Non-empty: when the study is a pure grid of numeric axes, the engine also writes this output
    // as an N-D dataset /tables/<model>/<grid_name> with the axes as dimension scales.
    std::string grid_name;
    // Non-empty: NaN is a legitimate value of this output and means this (e.g. "never in tension").
    // Any other non-finite scalar makes the run flagged.
    std::string nan_means;
    ValueType type = ValueType::number;  // number or integer (OutputBuilder::add_integer)
};

// One optional history, stored ragged per run (opt-in with "outputs": {"series": true}).
struct SeriesDecl {
    std::string name;
    std::string unit;
    std::string description;
};

// One kind of outcome a model can report, with its source in the report: `sweep models MODEL`
// lists them. A flagged run completed and keeps its numbers (as the original program would have
// printed them), but the model says they are not reliable.
struct OutcomeDecl {
    std::string code;     // "eqsol_failed": the reason's code in /failures
    std::string status;   // "ok" (clean), "flagged" or "failed"
    std::string meaning;  // what happened, what it means for the numbers
    std::string source;   // where the report defines it (section, page, listing label)
};

// Why a run did not produce a clean result. Numerical outcomes are values, not exceptions.
enum class Outcome : std::uint8_t {
    ok = 0,
    not_converged,   // iteration cap hit (DYMOL 31 passes, EQSOL residual check, ...)
    step_underflow,  // RKGS IHLF > 10 and friends
    diverged,        // NaN/Inf or a state past physical limits
    invalid_input,   // combination of parameters the model rejects at run time
    timeout,         // RunContext deadline passed
    error,           // anything else (an exception escaped the model)
};

std::string_view to_string(Outcome outcome);

struct ScalarValue {
    std::uint32_t output = 0;  // index into Model::outputs()
    std::int32_t index = -1;   // for indexed outputs (1-based); -1 otherwise
    double value = 0.0;
};

struct SeriesValue {
    std::uint32_t series = 0;  // index into Model::series()
    std::vector<double> values;
};

struct RunResult {
    Outcome outcome = Outcome::ok;
    std::string message;  // required when outcome != ok or flagged: what failed, where, with numbers
    std::string flag_code;  // non-empty (with outcome ok): the run is flagged; a declared OutcomeDecl code
    std::vector<ScalarValue> scalars;
    std::vector<SeriesValue> series;

    void set(std::uint32_t output, double value) { scalars.push_back({output, -1, value}); }
    void set(std::uint32_t output, std::int32_t index, double value) {
        scalars.push_back({output, index, value});
    }
    void fail(Outcome why, std::string what) {
        outcome = why;
        message = std::move(what);
    }
    // Completed, numbers kept, but not reliable: `why` names the cause and, where known, the remedy.
    // A second flag adds its reason to the first (the first code stays).
    void flag(std::string code, std::string why) {
        if (flag_code.empty()) flag_code = std::move(code);
        message = message.empty() ? std::move(why) : message + "; " + why;
    }
    bool ok() const noexcept { return outcome == Outcome::ok; }  // completed (clean or flagged)
    bool flagged() const noexcept { return outcome == Outcome::ok && !flag_code.empty(); }
};

// What the engine tells a run. Models poll expired() in their outer loop (per time step or per
// position) and return Outcome::timeout when it says so.
struct RunContext {
    bool want_series = false;
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    bool expired() const { return std::chrono::steady_clock::now() > deadline; }
};

// `sweep import NAME FILE`: reads a legacy input file into a study JSON (or a vehicle definition).
// Throws FileInputError naming the file and "line N" on bad input.
struct Importer {
    std::string name;     // e.g. "train-deck"
    std::string summary;  // one line for --help
    std::function<json(const std::filesystem::path& file)> read;
};

// A finished results file, as a model-specific command sees it (numeric columns only).
struct ResultsTable {
    json study;                                 // the study as given, $refs inlined
    std::string model;
    std::vector<std::int64_t> run_id;
    std::vector<int> status;                    // 0 ok, 1 failed, 2 not run, 3 flagged
    std::vector<std::string> failure_message;   // per row: the failure or flag reason ("" when ok)
    std::vector<std::string> failure_code;      // per row: the Outcome name or the flag code ("" when ok)
    std::vector<std::string> columns;           // numeric /runs columns
    std::vector<std::string> units;
    std::vector<std::vector<double>> data;      // data[c][row]

    const std::vector<double>* column(std::string_view name) const {
        for (std::size_t c = 0; c < columns.size(); ++c) if (columns[c] == name) return &data[c];
        return nullptr;
    }
};

struct CommandServices {
    std::function<ResultsTable(const std::filesystem::path& results_file)> load_results;
    // Before any work: refuses an output that is one of `inputs`, a device, a FIFO, a socket, a
    // directory or a symbolic link out of its folder (InputError); returns the path to write.
    std::function<std::filesystem::path(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs)>
        check_output;
    // Writes a whole file under a temporary name and renames it over `out` (never truncates it).
    std::function<void(const std::filesystem::path& out, const std::string& text)> write_output;
};

// A model-specific subcommand, e.g. `sweep nrmm-table OUT.h5 -o FILE`. `args` are the words after
// the command name; return the process exit code (0 ok, 2 bad input). Throw InputError /
// FileInputError for bad input: the CLI prints it as "sweep: FILE: pointer: message".
struct Command {
    std::string name;
    std::string summary;
    std::string usage;  // e.g. "OUT.h5 [-o FILE]"
    std::function<int(const std::vector<std::string>& args, const CommandServices& services)> run;
};

class Model {
public:
    virtual ~Model() = default;

    virtual std::string_view name() const = 0;
    // Bump it with any change of the numbers or outcomes (an output's value, a run that now fails,
    // is flagged or succeeds, a default, a parameter or output added or removed): --resume, merge
    // and `sweep run --reuse` trust stored runs of the same name and version to be what run()
    // returns now (CONTRIBUTING.md, "When to bump Model::version()").
    virtual std::string_view version() const = 0;
    virtual std::string_view description() const = 0;  // one line: the report it ports

    virtual const std::vector<ParameterDecl>& parameters() const = 0;
    virtual const std::vector<OutputDecl>& outputs() const = 0;
    virtual const std::vector<SeriesDecl>& series() const { static const std::vector<SeriesDecl> none; return none; }
    // The outcomes this model reports beyond plain ok (clean and not), each with its source.
    virtual const std::vector<OutcomeDecl>& outcomes() const { static const std::vector<OutcomeDecl> none; return none; }
    virtual std::vector<Importer> importers() const { return {}; }
    virtual std::vector<Command> commands() const { return {}; }

    // Full validation of one complete model input (cross-field rules included). Throws InputError
    // with a pointer relative to `input` (e.g. "/cars/2/weight_kips") and a message naming the
    // expected type or range. Must not run the physics. Called from several threads at once
    // (the validator checks an axis's values in parallel), like run().
    virtual void check(const json& input) const = 0;

    // Run once. Pure: no global state, safe to call concurrently from many threads. Bad input found
    // here may throw InputError (recorded as a failed run); numerical trouble is reported through
    // RunResult::outcome.
    virtual RunResult run(const json& input, const RunContext& context) const = 0;

    // Default for the per-run time budget, in seconds (overridable per study).
    virtual double default_time_budget_s() const { return 600.0; }

    // A model whose declarations come from the study itself (the `command` model runs an external
    // program whose outputs the study declares) returns a model specialised for the study: the
    // engine then validates, runs and stores the study with it. `base` is the study's base input,
    // `study_dir` the study file's folder. nullptr (the default): this model serves every study.
    // Throws InputError with a pointer relative to `base`.
    virtual std::shared_ptr<const Model> for_study(const json& base, const std::filesystem::path& study_dir) const {
        (void)base;
        (void)study_dir;
        return nullptr;
    }
};

inline std::string_view to_string(Outcome outcome) {
    switch (outcome) {
    case Outcome::ok: return "ok";
    case Outcome::not_converged: return "not_converged";
    case Outcome::step_underflow: return "step_underflow";
    case Outcome::diverged: return "diverged";
    case Outcome::invalid_input: return "invalid_input";
    case Outcome::timeout: return "timeout";
    case Outcome::error: return "error";
    }
    return "error";
}

}  // namespace sweep
