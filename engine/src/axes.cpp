#include "sweep/axes.hpp"

#include <algorithm>
#include <limits>

#include "sweep/error.hpp"
#include "sweep/hash.hpp"
#include "sweep/study.hpp"

namespace sweep {

std::string_view Axis::to_string_kind(Kind kind) {
    switch (kind) {
    case Axis::Kind::values: return "values";
    case Axis::Kind::range: return "range";
    case Axis::Kind::linspace: return "linspace";
    case Axis::Kind::zip: return "zip";
    case Axis::Kind::cases: return "cases";
    case Axis::Kind::sample: return "sample";
    case Axis::Kind::saltelli: return "saltelli";
    case Axis::Kind::morris: return "morris";
    }
    return "values";
}

std::size_t Axis::size() const {
    if (kind == Kind::cases) return cases.size();
    return params.empty() ? 0 : params.front().values.size();
}

void Axis::apply(std::size_t index, json& input) const {
    if (kind == Kind::cases) {
        deep_merge(input, cases[index]);
        return;
    }
    for (const auto& param : params) param.path.assign(input, param.values[index]);
}

bool Axis::numeric_single_param() const {
    if (kind == Kind::cases || kind == Kind::zip || sampled() || params.size() != 1) return false;
    for (const auto& v : params.front().values) {
        if (!v.is_number()) return false;
    }
    return true;
}

namespace {

bool is_prefix(const ParamPath& a, const ParamPath& b) {  // a's tokens start b's (or equal them)
    const auto& x = a.tokens();
    const auto& y = b.tokens();
    return x.size() <= y.size() && std::equal(x.begin(), x.end(), y.begin());
}

// Writes that commute and never touch a container another write passes through: rewriting them
// in place over an earlier run's input gives exactly the input built from a fresh copy of the base.
bool disjoint_leaves(const std::vector<Axis>& axes) {
    std::vector<const ParamPath*> paths;
    for (const auto& axis : axes) {
        if (axis.kind == Axis::Kind::cases) return false;  // a merge may add keys a later case lacks
        for (const auto& param : axis.params) paths.push_back(&param.path);
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
        for (std::size_t j = i + 1; j < paths.size(); ++j) {
            if (is_prefix(*paths[i], *paths[j]) || is_prefix(*paths[j], *paths[i])) return false;
        }
    }
    return true;
}

}  // namespace

RunPlan::RunPlan(json base, std::vector<Axis> axes) : base_(std::move(base)), axes_(std::move(axes)) {
    strides_.assign(axes_.size(), 1);
    run_count_ = 1;
    for (std::size_t a = axes_.size(); a-- > 0;) {
        strides_[a] = run_count_;
        const std::uint64_t n = axes_[a].size();
        if (n == 0) throw InputError(axes_[a].pointer, "empty axis (expected at least one value)");
        if (run_count_ > std::numeric_limits<std::uint64_t>::max() / n) {
            throw InputError("/axes", "the axes multiply to more than 2^64 runs");
        }
        run_count_ *= n;
    }
    leaves_disjoint_ = disjoint_leaves(axes_);
}

std::vector<std::size_t> RunPlan::indices(std::uint64_t run_id) const {
    std::vector<std::size_t> out(axes_.size());
    for (std::size_t a = 0; a < axes_.size(); ++a) {
        out[a] = static_cast<std::size_t>(run_id / strides_[a]);
        run_id %= strides_[a];
    }
    return out;
}

json RunPlan::input(std::uint64_t run_id) const {
    json in = base_;
    const auto idx = indices(run_id);
    for (std::size_t a = 0; a < axes_.size(); ++a) axes_[a].apply(idx[a], in);
    if (finish_) finish_(in);
    return in;
}

void RunPlan::fill_input(std::uint64_t run_id, json& work) const {
    if (!leaves_disjoint_ || work.is_null()) work = base_;
    try {
        for (std::size_t a = 0; a < axes_.size(); ++a) axes_[a].apply(index(run_id, a), work);
        if (finish_) finish_(work);
    } catch (...) {
        work = nullptr;  // half rewritten: the next call starts from the base
        throw;
    }
}

json RunPlan::point(std::uint64_t run_id) const {
    json p = json::object();
    const auto idx = indices(run_id);
    for (std::size_t a = 0; a < axes_.size(); ++a) {
        const auto& axis = axes_[a];
        if (axis.kind == Axis::Kind::cases) {
            p[axis.case_column] = axis.cases[idx[a]];
        } else {
            for (const auto& param : axis.params) p[param.path.text()] = param.values[idx[a]];
        }
    }
    return p;
}

std::uint64_t RunPlan::point_hash(std::uint64_t run_id) const { return fnv1a64(canonical_dump(point(run_id))); }

}  // namespace sweep
