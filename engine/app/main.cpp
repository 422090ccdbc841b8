#include "cli.hpp"
#include "models/register_all.hpp"

int main(int argc, char** argv) {
    const sweep::Registry registry(sweep::models::all_models());
    return sweep::cli::sweep_main(argc, argv, registry);
}
