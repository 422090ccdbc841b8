// Declaring outputs and series by name: each add() hands back the index RunResult::set and
// SeriesValue take, so a model keeps the index next to the declaration instead of counting
// positions in a parallel enum.
//
//   struct Outputs { std::vector<OutputDecl> decls; std::uint32_t peak; };
//   Outputs make_outputs() {
//       OutputBuilder b;
//       Outputs o;
//       o.peak = b.add({"peak_m", "m", "largest |x|"});
//       o.steps = b.add_integer({"steps", "1", "time steps computed"});  // an int64 column
//       o.decls = b.take();
//       return o;
//   }
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "sweep/model.hpp"

namespace sweep {

template <class Decl>
class DeclarationBuilder {
public:
    // Appends `decl`; returns its index in the finished list.
    std::uint32_t add(Decl decl) {
        decls_.push_back(std::move(decl));
        return static_cast<std::uint32_t>(decls_.size() - 1);
    }
    std::size_t size() const noexcept { return decls_.size(); }
    // The list, in the order of the add() calls (the builder is left empty).
    std::vector<Decl> take() { return std::exchange(decls_, {}); }

private:
    std::vector<Decl> decls_;
};

class OutputBuilder : public DeclarationBuilder<OutputDecl> {
public:
    // An output whose values are whole numbers (counts, codes, positions): stored as int64.
    std::uint32_t add_integer(OutputDecl decl) {
        decl.type = ValueType::integer;
        return add(std::move(decl));
    }
};
using SeriesBuilder = DeclarationBuilder<SeriesDecl>;

// What `build` returns, built on the first call (a thread-safe static) and kept: the accessor of a
// model's declarations, `const Outputs& declared_outputs() { return built_once<build_outputs>(); }`.
template <auto build>
const auto& built_once() {
    static const auto value = build();
    return value;
}

}  // namespace sweep
