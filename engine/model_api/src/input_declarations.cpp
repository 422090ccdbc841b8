#include "sweep/input_declarations.hpp"

#include <stdexcept>

#include "sweep/parameter_builder.hpp"

namespace sweep {
namespace {

// "vehicle.supports[].x_in" -> vehicle, supports, [], x_in
std::vector<std::string> tokens(std::string_view path) {
    std::vector<std::string> out;
    std::string key;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (path[i] == '.' || path[i] == '[') {
            if (!key.empty()) out.push_back(std::move(key));
            key.clear();
            if (path[i] == '[') {
                out.emplace_back("[]");
                ++i;  // the ']'
            }
        } else {
            key += path[i];
        }
    }
    if (!key.empty()) out.push_back(std::move(key));
    return out;
}

bool is_container(const ParameterDecl& decl) {
    return decl.type == ValueType::object || decl.type == ValueType::array || decl.type == ValueType::any;
}

}  // namespace

InputDeclarations::InputDeclarations(const std::vector<ParameterDecl>& decls, bool record_reads) : record_reads_(record_reads) {
    nodes_.emplace_back();
    for (const auto& decl : decls) {
        std::uint32_t at = root;
        for (auto& token : tokens(decl.path)) at = add_child(at, std::move(token));
        nodes_[at].decl = &decl;
        nodes_[at].range = declare::range_of(decl);
    }
    // (views into the children's keys: taken once nodes_ no longer moves)
    for (auto& node : nodes_) {
        for (std::uint32_t c : node.children) node.keys.push_back(nodes_[c].key);
    }
    read_.assign(nodes_.size(), 0);
}

std::uint32_t InputDeclarations::add_child(std::uint32_t parent, std::string key) {
    if (auto found = find_child(parent, key)) return *found;
    Node node;
    node.path = nodes_[parent].path.empty() ? key : key == "[]" ? nodes_[parent].path + key : nodes_[parent].path + "." + key;
    node.key = std::move(key);
    nodes_.push_back(std::move(node));
    const auto index = static_cast<std::uint32_t>(nodes_.size() - 1);
    nodes_[parent].children.push_back(index);
    return index;
}

// Models read their whole input every run: one pass over the parent's keys, lengths first.
std::optional<std::uint32_t> InputDeclarations::find_child(std::uint32_t parent, std::string_view key) const {
    const Node& p = nodes_[parent];
    if (p.keys.size() != p.children.size()) {  // still building
        for (std::uint32_t c : p.children) {
            if (nodes_[c].key == key) return c;
        }
        return std::nullopt;
    }
    for (std::size_t i = 0; i < p.keys.size(); ++i) {
        if (p.keys[i].size() == key.size() && p.keys[i] == key) return p.children[i];
    }
    return std::nullopt;
}

std::uint32_t InputDeclarations::child(std::uint32_t parent, std::string_view key) const {
    if (auto found = find_child(parent, key)) return *found;
    const auto& p = nodes_[parent].path;
    throw std::logic_error("the model reads \"" + (p.empty() ? std::string(key) : p + "." + std::string(key)) +
                           "\", which it does not declare");
}

bool InputDeclarations::open(std::uint32_t index) const {
    const Node& n = nodes_[index];
    return n.decl && is_container(*n.decl) && n.children.empty();
}

InputView InputDeclarations::view(const nlohmann::json& input, std::string pointer) const {
    return InputView(input, std::move(pointer), this, root);
}

std::vector<std::string> InputDeclarations::unread() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (nodes_[i].decl && !read_[i]) out.push_back(nodes_[i].decl->path);
    }
    return out;
}

// The InputView side of reading through declarations.

InputView::InputView(const nlohmann::json& value, std::string pointer, const InputDeclarations* decls, std::uint32_t node)
    : value_(&value), pointer_(std::move(pointer)), decls_(decls), node_(node) {}

void InputView::misuse(std::uint32_t node, const std::string& what) const {
    throw std::logic_error("the model's read of \"" + decls_->node(node).path + "\": " + what);
}

InputView::Read InputView::read(std::string_view key, ValueType type, const Range& given) const {
    if (!decls_) return {&given, nullptr, nullptr, 0};
    const std::uint32_t i = decls_->child(node_, key);
    const auto& n = decls_->node(i);
    if (!n.decl || n.decl->type != type) {
        misuse(i, "read as " + declare::type_name(type) + ", declared " + (n.decl ? declare::type_name(n.decl->type) : "an object"));
    }
    if (given.min || given.max) misuse(i, "its range is declared: read it without one");
    decls_->mark_read(i);
    return {&n.range, n.decl->default_value.is_null() ? nullptr : &n.decl->default_value, &n.decl->choices, i};
}

// An object or array field: its node (0 when undeclared) and its declared default, if any.
const nlohmann::json* InputView::container(std::string_view key, ValueType type, std::uint32_t& node) const {
    if (!decls_) return nullptr;
    node = decls_->child(node_, key);
    const auto* decl = decls_->node(node).decl;
    if (decl && decl->type != type) misuse(node, "read as " + declare::type_name(type) + ", declared " + declare::type_name(decl->type));
    decls_->mark_read(node);
    return decl && !decl->default_value.is_null() ? &decl->default_value : nullptr;
}

InputView InputView::child(const nlohmann::json& value, std::string pointer, std::uint32_t node) const {
    const bool declared = decls_ && !decls_->open(node);
    return InputView(value, std::move(pointer), declared ? decls_ : nullptr, declared ? node : 0);
}

const nlohmann::json* InputView::value(std::string_view key) const {
    const Read r = read(key, ValueType::any, {});
    const nlohmann::json* v = present(key);
    return v ? v : r.fallback;
}

const ParameterDecl& InputView::declaration(std::string_view key) const {
    if (!decls_) throw std::logic_error("declaration(\"" + std::string(key) + "\") of a view read without declarations");
    const auto* decl = decls_->node(decls_->child(node_, key)).decl;
    if (!decl) throw std::logic_error("\"" + std::string(key) + "\" is an undeclared intermediate object");
    return *decl;
}

InputView InputView::declared_like(const InputView& like) const { return InputView(*value_, pointer_, like.decls_, like.node_); }

void InputView::only() const {
    if (!decls_) throw std::logic_error("only() without a list needs a view read through declarations");
    only(decls_->node(node_).keys);
}

}  // namespace sweep
