#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/model.hpp"

namespace sweep {

// Where a model not built into this binary came from: the plug-in file it was loaded from
// (sweep/plugin.hpp) and that file's sha256, both recorded in the results' /provenance.
struct ModelOrigin {
    std::string model;
    std::string file;
    std::string sha256;
};

class Registry {
public:
    explicit Registry(std::vector<std::shared_ptr<const Model>> models, std::vector<ModelOrigin> origins = {})
        : models_(std::move(models)), origins_(std::move(origins)) {}

    const std::vector<std::shared_ptr<const Model>>& models() const noexcept { return models_; }
    // nullptr when unknown
    std::shared_ptr<const Model> find(std::string_view name) const {
        for (const auto& m : models_) if (m->name() == name) return m;
        return nullptr;
    }
    // The plug-in a model was loaded from; nullptr for a model built in.
    const ModelOrigin* origin(std::string_view name) const {
        for (const auto& o : origins_) if (o.model == name) return &o;
        return nullptr;
    }

private:
    std::vector<std::shared_ptr<const Model>> models_;
    std::vector<ModelOrigin> origins_;
};

}  // namespace sweep
