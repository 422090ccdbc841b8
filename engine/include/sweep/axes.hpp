// Axes of a study and the lazy run plan: run_id -> parameter values, without materialising the grid.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/design.hpp"
#include "sweep/json_path.hpp"

namespace sweep {

using json = nlohmann::json;

// An axis's values, shared by every copy of the axis (the study's and the run plan's): a
// 10^6-value axis is one 16 MB array in memory, not one per copy. Immutable once built.
class AxisValues {
public:
    AxisValues() : values_(std::make_shared<const std::vector<json>>()) {}
    AxisValues(std::vector<json> values) : values_(std::make_shared<const std::vector<json>>(std::move(values))) {}  // NOLINT: implicit by design

    std::size_t size() const noexcept { return values_->size(); }
    bool empty() const noexcept { return values_->empty(); }
    const json& operator[](std::size_t i) const { return (*values_)[i]; }
    const json& front() const { return values_->front(); }
    const json& back() const { return values_->back(); }
    std::vector<json>::const_iterator begin() const { return values_->begin(); }
    std::vector<json>::const_iterator end() const { return values_->end(); }
    const std::vector<json>& all() const noexcept { return *values_; }
    friend bool operator==(const AxisValues& a, const AxisValues& b) { return a.all() == b.all(); }

private:
    std::shared_ptr<const std::vector<json>> values_;
};

struct AxisParam {
    ParamPath path;
    AxisValues values;
};

struct Axis {
    enum class Kind { values, range, linspace, zip, cases, sample, saltelli, morris };

    Kind kind = Kind::values;
    std::string pointer;             // where it is in the study, e.g. "/axes/2"
    std::vector<AxisParam> params;   // values/range/linspace: one; zip and sample: several; cases: none
    std::vector<json> cases;         // cases: partial inputs merged into the run input
    std::string case_column;         // cases: name of the case-index column ("case" unless named)
    std::vector<std::string> case_labels;  // cases: optional label per case
    std::shared_ptr<const AxisDesign> design;  // saltelli and morris: the blocks and matrices of the runs

    std::size_t size() const;
    void apply(std::size_t index, json& input) const;  // writes this axis's values for `index`
    // Whether every value is a number (for /tables dimension scales).
    bool numeric_single_param() const;
    // sample, saltelli, morris: values drawn rather than written; each parameter's only place in the
    // study is its [low, high] under params_pointer().
    bool sampled() const { return kind == Kind::sample || kind == Kind::saltelli || kind == Kind::morris; }
    std::string params_pointer() const { return pointer + "/" + std::string(to_string_kind(kind)) + "/params"; }
    static std::string_view to_string_kind(Kind kind);
};

inline std::string_view to_string(Axis::Kind kind) { return Axis::to_string_kind(kind); }

class RunPlan {
public:
    RunPlan() = default;
    RunPlan(json base, std::vector<Axis> axes);  // throws InputError if the product overflows

    std::uint64_t run_count() const noexcept { return run_count_; }
    const std::vector<Axis>& axes() const noexcept { return axes_; }
    const json& base() const noexcept { return base_; }

    std::vector<std::size_t> indices(std::uint64_t run_id) const;  // per axis, first axis slowest
    std::size_t index(std::uint64_t run_id, std::size_t axis) const {  // one axis, no allocation
        return static_cast<std::size_t>(run_id / strides_[axis] % axes_[axis].size());
    }
    json input(std::uint64_t run_id) const;                           // the complete model input
    // The same input written into `work`, which is null or what this call left there before (one
    // per thread). Where the axes only set disjoint leaves (no cases axis, no swept path equal to
    // or inside another), only those leaves are rewritten: the result equals input(run_id), without
    // copying the base per run. Otherwise, or after a throw, `work` is rebuilt from the base.
    void fill_input(std::uint64_t run_id, json& work) const;
    // Whether fill_input and the validator may rewrite leaves in place (see above).
    bool leaves_disjoint() const noexcept { return leaves_disjoint_; }
    // The swept values of the run as a canonical object {"param": value, ..., "case": i}; its hash
    // identifies the run's point independently of the run_id.
    json point(std::uint64_t run_id) const;
    std::uint64_t point_hash(std::uint64_t run_id) const;
    // Applied to every input input() and fill_input() make, last: the engine anchors relative
    // input-file names onto the study's folder (file_anchor.cpp). It must give the same result
    // whatever `work` held before (fill_input rewrites in place).
    void set_input_finish(std::function<void(json&)> finish) { finish_ = std::move(finish); }

private:
    std::function<void(json&)> finish_;
    json base_;
    std::vector<Axis> axes_;
    std::vector<std::uint64_t> strides_;
    std::uint64_t run_count_ = 1;
    bool leaves_disjoint_ = false;
};

}  // namespace sweep
