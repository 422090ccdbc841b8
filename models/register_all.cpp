#include "models/register_all.hpp"

#if SWEEP_HAVE_TRAIN
#include "models/train/plugin.hpp"
#endif
#if SWEEP_HAVE_DYMOL
#include "models/dymol/plugin.hpp"
#endif
#if SWEEP_HAVE_OBSTACLE
#include "models/obstacle/plugin.hpp"
#endif
#if SWEEP_HAVE_COMMAND
#include "models/command/plugin.hpp"
#endif
#if SWEEP_HAVE_ANALYTIC
#include "models/analytic/plugin.hpp"
#endif

namespace sweep::models {

std::vector<std::shared_ptr<const Model>> all_models() {
    std::vector<std::shared_ptr<const Model>> models;
#if SWEEP_HAVE_OBSTACLE
    models.push_back(make_obstacle_model());
#endif
#if SWEEP_HAVE_DYMOL
    models.push_back(make_dymol_model());
#endif
#if SWEEP_HAVE_TRAIN
    models.push_back(make_train_model());
#endif
#if SWEEP_HAVE_COMMAND
    models.push_back(make_command_model());
#endif
#if SWEEP_HAVE_ANALYTIC
    models.push_back(make_ishigami_model());
    models.push_back(make_sobol_g_model());
#endif
    return models;
}

}  // namespace sweep::models
