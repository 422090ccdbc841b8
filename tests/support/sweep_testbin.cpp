// The sweep CLI with the test-only oscillator model added: CLI tests of engine behaviour use it.
#include "cli.hpp"
#include "models/register_all.hpp"
#include "oscillator_model.hpp"

int main(int argc, char** argv) {
    auto models = sweep::models::all_models();
    models.push_back(sweep::models::make_oscillator_model());
    return sweep::cli::sweep_main(argc, argv, models);
}
