// The entry points the fuzz targets and the regression test share: each feeds one input to the
// code that reads untrusted files and reports what happened. Expected rejections (InputError,
// FileInputError, OutputError, any std::exception from bad input) come back as their message; a
// crash, a sanitizer report, a hang or a runaway allocation is the bug being looked for.
#pragma once

#include <string>
#include <string_view>

namespace sweep::fuzz {

// "ok" when the input was accepted, otherwise the exception's what() with the temporary input
// path replaced by "INPUT" (so the text is the same in every process).
using Outcome = std::string;

// A study file's text: sweep::parse_study, then resolve_model + validate_study against the real
// registry. The study is named configs/fuzz.json, so the example studies' `$ref`s resolve.
Outcome study(std::string_view text);

// A legacy input file through the importer of that name ("train-deck", "dymol-deck",
// "obs78b-vehicle", "obs78b-terrain"). Throws std::invalid_argument for an unknown name.
Outcome importer(const std::string& name, std::string_view bytes);

// A (mutated) results file through read_summary, read_table and study_from_results, as `sweep
// info` and `sweep merge` use them.
Outcome results(std::string_view bytes);

}  // namespace sweep::fuzz
