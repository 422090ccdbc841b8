// Checks a study against its model's declarations before anything runs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/registry.hpp"
#include "sweep/study.hpp"

namespace sweep {

// A value outside its usual range: "FILE: POINTER: warning: MESSAGE" as the CLI prints it.
struct ValidationWarning {
    std::string file, pointer, message;
};

struct ValidateOptions {
    bool force = false;  // allow more runs than the study's limit
    // model.check() is called on the first run's input varied one axis value at a time; past this
    // many values on one axis the rest are left to run time (recorded as invalid_input failures).
    std::size_t max_checked_values_per_axis = 100'000;
    unsigned threads = 0;  // for those checks: 0 = every core (the model's check must be thread-safe, as its run is)
    // Receives one warning per parameter with a value outside the range its report was written for,
    // in the order found. Null: not collected.
    std::vector<ValidationWarning>* warnings = nullptr;
    // Every input file the checked inputs name exists (file_anchor.hpp: relative to the study's
    // folder), reported with the name given and the path looked for (the model's check() may read
    // the file too: this message comes first).
    bool check_input_files = true;
};

// Resolves the model, checks every swept path, value type and range, the base input and the
// model's own rules. Throws FileInputError naming the study (or $ref) file and pointer.
std::shared_ptr<const Model> resolve_model(const Study& study, const Registry& registry);
RunPlan validate_study(const Study& study, const Model& model, const ValidateOptions& options = {});

// A rough size of the results file: 8 bytes a numeric cell, plus a fixed part; with `want_series`,
// the histories too, as long and as compressible as those of a few trial runs (size_estimate.cpp).
std::uint64_t estimate_output_bytes(const Model& model, const RunPlan& plan, bool want_series = false);

// The declaration a parameter path is governed by (exact, or an open container above it), or
// nullptr. Used for column units and descriptions.
const ParameterDecl* find_declaration(const Model& model, const ParamPath& path);

}  // namespace sweep
