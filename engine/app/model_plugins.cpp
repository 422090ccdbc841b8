#include "model_plugins.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include <dlfcn.h>

#include "sweep/error.hpp"
#include "sweep/identity.hpp"
#include "sweep/plugin.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

namespace {

// A plug-in's model as the engine sees it: every call goes to the plug-in's, but the version
// names the build (the file's hash), and so does a model specialised for a study.
class PluginModel final : public Model {
public:
    PluginModel(std::shared_ptr<const Model> inner, const std::string& build)
        : inner_(std::move(inner)), version_(std::string(inner_->version()) + "+plugin." + build), build_(build) {}

    std::string_view name() const override { return inner_->name(); }
    std::string_view version() const override { return version_; }
    std::string_view description() const override { return inner_->description(); }
    const std::vector<ParameterDecl>& parameters() const override { return inner_->parameters(); }
    const std::vector<OutputDecl>& outputs() const override { return inner_->outputs(); }
    const std::vector<SeriesDecl>& series() const override { return inner_->series(); }
    const std::vector<OutcomeDecl>& outcomes() const override { return inner_->outcomes(); }
    std::vector<Importer> importers() const override { return inner_->importers(); }
    std::vector<Command> commands() const override { return inner_->commands(); }
    void check(const json& input) const override { inner_->check(input); }
    RunResult run(const json& input, const RunContext& context) const override { return inner_->run(input, context); }
    double default_time_budget_s() const override { return inner_->default_time_budget_s(); }
    std::shared_ptr<const Model> for_study(const json& base, const fs::path& study_dir) const override {
        auto own = inner_->for_study(base, study_dir);
        return own ? std::make_shared<PluginModel>(std::move(own), build_) : nullptr;
    }

private:
    std::shared_ptr<const Model> inner_;
    std::string version_, build_;
};

struct Loaded {
    std::shared_ptr<const Model> model;
    ModelOrigin origin;
};

// The library stays loaded until the process ends: its code backs the model, the objects the
// model handed out (declarations, commands) and the exceptions it throws.
Loaded load_plugin(const fs::path& file) {
    const std::string name = file.string();
    void* library = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        const char* why = ::dlerror();
        throw FileInputError(name, "", std::string("cannot load this model plug-in: ") + (why ? why : "unknown reason"));
    }
    using Entry = const ModelPlugin* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(library, "sweep_model_plugin"));
    if (!entry) {
        throw FileInputError(name, "",
                             "not a sweep model plug-in: it exports no sweep_model_plugin() (SWEEP_MODEL_PLUGIN in sweep/plugin.hpp)");
    }
    const ModelPlugin* plugin = entry();
    if (!plugin || plugin->api_version != model_api_version) {
        throw FileInputError(name, "",
                             "model plug-in built against model API version " +
                                 (plugin ? std::to_string(plugin->api_version) : std::string("unknown")) +
                                 ", but this sweep has model API version " + std::to_string(model_api_version) +
                                 ": rebuild it against this sweep (find_package(sweep) from its prefix)");
    }
    if (!plugin->abi || std::string(plugin->abi) != model_api_abi) {
        throw FileInputError(name, "",
                             std::string("model plug-in built with the C++ library ABI \"") + (plugin->abi ? plugin->abi : "") +
                                 "\", but this sweep uses \"" + model_api_abi + "\": rebuild it with the same compiler");
    }
    auto inner = plugin->make_model ? plugin->make_model() : nullptr;
    if (!inner) throw FileInputError(name, "", "the model plug-in's factory returned no model");
    const InputFile hashed = hash_input_file(name);
    auto model = std::make_shared<PluginModel>(std::move(inner), hashed.sha256.substr(0, 16));
    return {model, {std::string(model->name()), name, hashed.sha256}};
}

// The plug-in files a folder holds, by name; a file named directly is taken as it is.
std::vector<fs::path> plugin_files(const fs::path& entry, bool must_exist) {
    std::error_code ec;
    if (fs::is_regular_file(entry, ec)) return {entry};
    if (!fs::is_directory(entry, ec)) {
        if (must_exist) throw InputError("SWEEP_MODEL_PATH", "\"" + entry.string() + "\" is neither a plug-in file nor a folder");
        return {};
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(entry)) {
        if (e.path().extension() == ".so" && e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The installed folder first, then SWEEP_MODEL_PATH's entries in order.
std::vector<fs::path> all_plugin_files() {
    std::vector<fs::path> files = plugin_files(installed_plugin_dir(), false);
    const char* path = std::getenv("SWEEP_MODEL_PATH");
    std::string rest = path ? path : "";
    while (!rest.empty()) {
        const auto colon = rest.find(':');
        const std::string entry = rest.substr(0, colon);
        rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
        if (entry.empty()) continue;
        for (auto& f : plugin_files(fs::absolute(entry), true)) files.push_back(std::move(f));
    }
    return files;
}

}  // namespace

fs::path installed_plugin_dir() {
    std::error_code ec;
    const auto exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : (exe.parent_path() / SWEEP_INSTALLED_PLUGIN_DIR).lexically_normal();
}

Registry with_plugins(const std::vector<std::shared_ptr<const Model>>& built_in) {
    std::vector<std::shared_ptr<const Model>> models = built_in;
    std::vector<ModelOrigin> origins;
    std::vector<fs::path> seen;
    for (const auto& file : all_plugin_files()) {
        const fs::path canonical = fs::weakly_canonical(file);
        if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;  // one file named twice
        seen.push_back(canonical);
        auto loaded = load_plugin(file);
        const auto& name = loaded.origin.model;
        for (const auto& m : models) {
            if (m->name() != name) continue;
            const auto other = std::find_if(origins.begin(), origins.end(), [&](const ModelOrigin& o) { return o.model == name; });
            throw FileInputError(file.string(), "",
                                 "this plug-in's model \"" + name + "\" has the name of " +
                                     (other == origins.end() ? "a model built into sweep" : "the plug-in " + other->file) +
                                     ": model names must be unique (rename it in its name())");
        }
        models.push_back(std::move(loaded.model));
        origins.push_back(std::move(loaded.origin));
    }
    return Registry(std::move(models), std::move(origins));
}

}  // namespace sweep::cli
