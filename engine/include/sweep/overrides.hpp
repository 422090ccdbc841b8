// Command-line overrides of a study (`--set PATH=VALUE`, `--axis PARAM=V1,V2,...` or
// `--axis PARAM=START:STOP:STEP`), applied to the study document once its $refs are inlined, so
// the results file's /study/json holds the study as run. Errors name the argument: "--set #2: ...".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep {

struct StudyOverrides {
    std::vector<std::string> set;   // "PATH=VALUE": base.PATH = VALUE (JSON; a bare word is a string)
    std::vector<std::string> axis;  // "PARAM=V1,V2,..." or "PARAM=START:STOP:STEP": replaces PARAM's axis, else adds one
    bool empty() const noexcept { return set.empty() && axis.empty(); }
};

// Where each override landed in the document: pointer -> "--set #k" (for error messages).
struct OverrideOrigin {
    std::string pointer;
    std::string argument;
};

// Applies the overrides in order (every --set, then every --axis). Throws InputError("--set #k" or
// "--axis #k", ...) for a malformed argument or one that cannot apply.
std::vector<OverrideOrigin> apply_overrides(nlohmann::json& study_document, const StudyOverrides& overrides);

}  // namespace sweep
