// Models built out of tree (sweep/plugin.hpp), loaded when sweep starts: every *.so in the
// installed plug-in folder (PREFIX/lib/sweep/models beside PREFIX/bin/sweep), then every folder
// or file SWEEP_MODEL_PATH names (colon-separated). They are loaded before the command line is
// parsed because a model may add subcommands (Model::commands()), which is why the path is an
// environment variable and not an option.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sweep/registry.hpp"

namespace sweep::cli {

// The folder an installed sweep loads plug-ins from, whether or not it exists.
std::filesystem::path installed_plugin_dir();

// The built-in models plus every plug-in found. A plug-in that cannot be loaded, exports no
// sweep_model_plugin(), was built against another model API or names a model already known is
// an InputError naming its file. Each plug-in model's version() carries the first 16 hex digits
// of its file's sha256 ("1.0.0+plugin.0123456789abcdef"), so --resume, merge and --reuse never
// mix runs of two builds of one plug-in.
Registry with_plugins(const std::vector<std::shared_ptr<const Model>>& built_in);

}  // namespace sweep::cli
