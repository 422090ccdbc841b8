// Where the command line finds its Python scripts (plot.py, sweep_results.py): beside an installed
// binary (PREFIX/bin/sweep -> PREFIX/share/sweep/python), else the source tree it was built from.
#pragma once

#include <filesystem>

namespace sweep::cli {

std::filesystem::path python_dir();

}  // namespace sweep::cli
