// The two commands with their streams passed in (commands() binds std::cout and std::cerr), so
// tests can run them whole. Return the exit code: 0 ok, 2 usage error (message on `err`).
// Bad input files throw FileInputError, which the sweep CLI prints.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::obstacle::table {

inline constexpr const char* nrmm_table_usage = "OUT.h5 [-o FILE] [--allow-flagged]";
inline constexpr const char* interp_usage = "TABLE --height H --angle A --width W";

int run_nrmm_table(const std::vector<std::string>& args, const CommandServices& services, std::ostream& out,
                   std::ostream& err);

int run_interp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace sweep::models::obstacle::table
