#include "models/obstacle/table_commands.hpp"

#include <iostream>

#include "models/obstacle/table/cli.hpp"
#include "models/obstacle/table/terrain_file.hpp"

namespace sweep::models::obstacle::table {

std::vector<sweep::Command> commands() {
    return {
        {"nrmm-table", "write an obstacle study as the legacy NRMM/OBS78B table text", nrmm_table_usage,
         [](const std::vector<std::string>& args, const CommandServices& services) {
             return run_nrmm_table(args, services, std::cout, std::cerr);
         }},
        {"interp", "3-D linear interpolation in an obstacle table, as NRMM's areal module does",
         interp_usage,
         [](const std::vector<std::string>& args, const CommandServices&) {
             return run_interp(args, std::cout, std::cerr);
         }},
    };
}

std::vector<sweep::Importer> importers() {
    return {
        {"obs78b-terrain", "OBS78B terrain file (Table III.B.1) -> the obstacle axes of a study", import_terrain_file},
    };
}

}  // namespace sweep::models::obstacle::table
