// A model's parameter declarations as the reader of its input: each bound, default and choice list
// is stated once, in the declaration, and InputView takes it from there.
//
//   const InputDeclarations& decls = ...;        // built once from Model::parameters()
//   const InputView in = decls.view(json);        // the root of the model input
//   double h = in.object("obstacle").number("height_in");   // range and default of "obstacle.height_in"
//   for (const auto& s : in.array("supports")) s.number("x_in");  // "supports[].x_in"
//
// A read of a field that has no declaration, of a declared field as another type, or one that
// restates a declared range, choice list or default is a programming error (std::logic_error), so
// every test that parses an input checks it. Below an open container (an object, array or any
// without declared children) the views are undeclared again, as the engine's validator treats them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/input.hpp"
#include "sweep/model.hpp"

namespace sweep {

class InputDeclarations {
public:
    // `decls` must outlive this index (models keep theirs in a function-local static). With
    // `record_reads` (tests only: not thread-safe) every declaration a view reads is noted.
    explicit InputDeclarations(const std::vector<ParameterDecl>& decls, bool record_reads = false);
    InputDeclarations(std::vector<ParameterDecl>&&, bool = false) = delete;  // it would point into a temporary

    // The root view of a model input (`pointer` relative to it, "" for the root).
    InputView view(const nlohmann::json& input, std::string pointer = "") const;

    // The declared paths no view has read since construction (with record_reads), in declaration
    // order: what a test compares with the paths a model documents as read elsewhere.
    std::vector<std::string> unread() const;

    // How InputView walks the table.
    struct Node {
        const ParameterDecl* decl = nullptr;  // nullptr: the root or an undeclared intermediate object
        std::string key;                      // the last token: "height_in", "[]"
        std::string path;                     // "vehicle.supports[].x_in"
        Range range;                          // the declared bounds
        std::vector<std::uint32_t> children;
        std::vector<std::string_view> keys;  // the children's keys, side by side: what a read scans and only() accepts
    };
    static constexpr std::uint32_t root = 0;
    const Node& node(std::uint32_t index) const { return nodes_[index]; }
    // The child `key` of `parent`; std::logic_error naming the path when it is not declared.
    std::uint32_t child(std::uint32_t parent, std::string_view key) const;
    std::optional<std::uint32_t> find_child(std::uint32_t parent, std::string_view key) const;
    // An object, array or any whose insides are not declared: the model reads them unchecked.
    bool open(std::uint32_t index) const;
    void mark_read(std::uint32_t index) const {
        if (record_reads_) read_[index] = 1;
    }

private:
    std::uint32_t add_child(std::uint32_t parent, std::string key);

    std::vector<Node> nodes_;
    bool record_reads_ = false;
    mutable std::vector<unsigned char> read_;
};

// The index of a model's declarations, built on first use: `declarations_of<declared_parameters>()`.
template <const std::vector<ParameterDecl>& (*Declared)()>
const InputDeclarations& declarations_of() {
    static const InputDeclarations index(Declared());
    return index;
}

}  // namespace sweep
