#include "cli.hpp"
#include "models/register_all.hpp"

int main(int argc, char** argv) { return sweep::cli::sweep_main(argc, argv, sweep::models::all_models()); }
