// --set PATH=VALUE and --axis PARAM=... of run, plan, validate and submit (sweep/overrides.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include "sweep/overrides.hpp"

namespace sweep::cli {

inline void add_override_options(CLI::App* cmd, StudyOverrides& overrides) {
    cmd->add_option("--set", overrides.set, "set a value of the base: PATH=VALUE (JSON; a bare word is a string); repeatable")
        ->type_size(1)
        ->allow_extra_args(false);
    cmd->add_option("--axis", overrides.axis, "replace or add the axis of PARAM: PARAM=V1,V2,... or PARAM=START:STOP:STEP; repeatable")
        ->type_size(1)
        ->allow_extra_args(false);
}

}  // namespace sweep::cli
