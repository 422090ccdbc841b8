#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "sweep/model.hpp"

namespace sweep {

class Registry {
public:
    explicit Registry(std::vector<std::shared_ptr<const Model>> models) : models_(std::move(models)) {}

    const std::vector<std::shared_ptr<const Model>>& models() const noexcept { return models_; }
    // nullptr when unknown
    std::shared_ptr<const Model> find(std::string_view name) const {
        for (const auto& m : models_) if (m->name() == name) return m;
        return nullptr;
    }

private:
    std::vector<std::shared_ptr<const Model>> models_;
};

}  // namespace sweep
