// The obstacle model's table tools, for the obstacle Model to append to its commands()/importers():
//   sweep nrmm-table OUT.h5 [-o FILE]                         the study as the legacy NRMM table text
//   sweep interp TABLE --height H --angle A --width W         NRMM's 3-D interpolation in such a table
//   sweep import obs78b-terrain FILE [-o STUDY.json]           a terrain file as the obstacle axes
#pragma once

#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::obstacle::table {

std::vector<sweep::Command> commands();    // nrmm-table, interp
std::vector<sweep::Importer> importers();  // obs78b-terrain

}  // namespace sweep::models::obstacle::table
