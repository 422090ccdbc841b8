#include "row_filter.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "sweep/error.hpp"
#include "sweep/input.hpp"

namespace sweep::rows {
namespace {

[[noreturn]] void fail(std::size_t position, const std::string& message) {
    throw InputError("--where", "position " + std::to_string(position) + ": " + message);
}

enum class Tok { ident, number, text, op, open, close, end };

struct Token {
    Tok kind = Tok::end;
    std::string text;
    double number = 0.0;
    std::size_t position = 0;  // 1-based
};

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' || c == ']' || c == '{' || c == '}';
}

std::vector<Token> tokenize(const std::string& s) {
    std::vector<Token> out;
    std::size_t i = 0;
    auto number_may_start = [&] {
        return out.empty() || out.back().kind == Tok::op || out.back().kind == Tok::open || out.back().text == "and" ||
               out.back().text == "or" || out.back().text == "not";
    };
    while (i < s.size()) {
        const char c = s[i];
        const std::size_t at = i + 1;
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        if (c == '(' || c == ')') {
            out.push_back({c == '(' ? Tok::open : Tok::close, std::string(1, c), 0.0, at});
            ++i;
            continue;
        }
        if (c == '\'' || c == '"') {
            const auto close = s.find(c, i + 1);
            if (close == std::string::npos) fail(at, std::string("the string opened here has no closing ") + c);
            out.push_back({Tok::text, s.substr(i + 1, close - i - 1), 0.0, at});
            i = close + 1;
            continue;
        }
        const bool sign =
            (c == '-' || c == '+') && i + 1 < s.size() && (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.');
        if (std::isdigit(static_cast<unsigned char>(c)) ||
            (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]))) || (sign && number_may_start())) {
            double v = 0.0;
            const char* first = s.data() + i + (c == '+' ? 1 : 0);
            const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
            if (ec != std::errc() || (end < s.data() + s.size() && ident_char(*end))) fail(at, "not a number");
            out.push_back({Tok::number, std::string(s.data() + i, end), v, at});
            i = static_cast<std::size_t>(end - s.data());
            continue;
        }
        if (ident_start(c)) {
            std::size_t j = i;
            while (j < s.size() && ident_char(s[j])) ++j;
            out.push_back({Tok::ident, s.substr(i, j - i), 0.0, at});
            i = j;
            continue;
        }
        for (const char* op : {"==", "!=", "<=", ">=", "<", ">"}) {
            if (s.compare(i, std::char_traits<char>::length(op), op) == 0) {
                out.push_back({Tok::op, op, 0.0, at});
                i += std::char_traits<char>::length(op);
                break;
            }
        }
        if (out.empty() || out.back().position != at) {
            if (c == '=') fail(at, "\"=\" is not an operator (use == to compare)");
            if (c == '&' || c == '|' || c == '!') fail(at, std::string("\"") + c + "\" is not an operator (use and, or, not, !=)");
            fail(at, std::string("unexpected character \"") + c + "\"");
        }
    }
    out.push_back({Tok::end, "", 0.0, s.size() + 1});
    return out;
}

constexpr const char* status_names[] = {"ok", "failed", "not_run", "flagged"};  // codes 0..3

int status_code(const std::string& name) {
    for (int k = 0; k < 4; ++k)
        if (name == status_names[k]) return k;
    return name == "not run" ? 2 : -1;
}

}  // namespace

struct Operand {
    enum class Kind { column, number, text } kind = Kind::number;
    std::size_t column = 0;
    double number = 0.0;
    std::string text;
    std::size_t position = 0;
    std::string name;  // of a column
    bool text_column = false;
};

struct Node {
    enum class Kind { or_, and_, not_, compare, truthy } kind = Kind::compare;
    std::unique_ptr<Node> left, right;
    Operand a, b;
    std::string op;

    bool eval(const Block& block, std::size_t row) const;
};

namespace {

template <class T>
bool compare(const std::string& op, const T& x, const T& y) {
    if (op == "==") return x == y;
    if (op == "!=") return !(x == y);
    if (op == "<") return x < y;
    if (op == "<=") return x <= y;
    if (op == ">") return x > y;
    return x >= y;
}

double number_of(const Operand& o, const Block& block, std::size_t row) {
    return o.kind == Operand::Kind::column ? block.numbers[o.column][row] : o.number;
}
const std::string& text_of(const Operand& o, const Block& block, std::size_t row) {
    return o.kind == Operand::Kind::column ? block.texts[o.column][row] : o.text;
}

class Parser {
public:
    Parser(const std::string& expression, const std::vector<std::string>& names, const std::vector<bool>& is_text,
           std::vector<std::string>& columns, std::vector<bool>& column_is_text)
        : tokens_(tokenize(expression)), names_(names), is_text_(is_text), columns_(columns), column_is_text_(column_is_text) {}

    std::unique_ptr<Node> parse() {
        if (peek().kind == Tok::end) fail(1, "the expression is empty");
        auto node = parse_or();
        if (peek().kind != Tok::end) fail(peek().position, "expected and, or or the end of the expression, got \"" + peek().text + "\"");
        return node;
    }

private:
    const Token& peek() const { return tokens_[next_]; }
    const Token& take() { return tokens_[next_++]; }
    bool keyword(const char* word) const { return peek().kind == Tok::ident && peek().text == word; }

    std::unique_ptr<Node> join(Node::Kind kind, std::unique_ptr<Node> left, std::unique_ptr<Node> right) {
        auto node = std::make_unique<Node>();
        node->kind = kind;
        node->left = std::move(left);
        node->right = std::move(right);
        return node;
    }
    std::unique_ptr<Node> parse_or() {
        auto node = parse_and();
        while (keyword("or")) {
            take();
            node = join(Node::Kind::or_, std::move(node), parse_and());
        }
        return node;
    }
    std::unique_ptr<Node> parse_and() {
        auto node = parse_not();
        while (keyword("and")) {
            take();
            node = join(Node::Kind::and_, std::move(node), parse_not());
        }
        return node;
    }
    std::unique_ptr<Node> parse_not() {
        if (!keyword("not")) return parse_comparison();
        take();
        return join(Node::Kind::not_, parse_not(), nullptr);
    }
    std::unique_ptr<Node> parse_comparison() {
        if (peek().kind == Tok::open) {
            const auto open = take().position;
            auto inner = parse_or();
            if (peek().kind != Tok::close) fail(peek().position, "expected \")\" to close the \"(\" at position " + std::to_string(open));
            take();
            return inner;
        }
        auto node = std::make_unique<Node>();
        node->a = operand();
        if (peek().kind != Tok::op) {
            if (node->a.kind != Operand::Kind::column || column_is_text_[node->a.column]) {
                fail(peek().position, "expected a comparison operator (== != < <= > >=) after \"" + tokens_[next_ - 1].text + "\"");
            }
            node->kind = Node::Kind::truthy;  // a bare number column: true where non-zero
            return node;
        }
        const Token& op = take();
        node->op = op.text;
        node->b = operand();
        check_types(*node, op.position);
        return node;
    }

    Operand operand() {
        const Token& t = take();
        Operand o;
        o.position = t.position;
        if (t.kind == Tok::number) {
            o.number = t.number;
            return o;
        }
        if (t.kind == Tok::text) {
            o.kind = Operand::Kind::text;
            o.text = t.text;
            return o;
        }
        if (t.kind != Tok::ident || t.text == "and" || t.text == "or" || t.text == "not") {
            fail(t.position, t.kind == Tok::end
                                 ? "the expression ends where a value was expected (a column, a number, a 'string' or a status name)"
                                 : "expected a column, a number, a 'string' or a status name, got \"" + t.text + "\"");
        }
        const auto it = std::find(names_.begin(), names_.end(), t.text);
        if (it != names_.end()) {
            o.kind = Operand::Kind::column;
            o.name = t.text;
            o.text_column = is_text_[static_cast<std::size_t>(it - names_.begin())];
            const auto known = std::find(columns_.begin(), columns_.end(), t.text);
            o.column = static_cast<std::size_t>(known - columns_.begin());
            if (known == columns_.end()) {
                columns_.push_back(t.text);
                column_is_text_.push_back(is_text_[static_cast<std::size_t>(it - names_.begin())]);
            }
            return o;
        }
        if (const int code = status_code(t.text); code >= 0) {
            o.number = code;
            return o;
        }
        if (t.text == "true" || t.text == "false") {
            o.number = t.text == "true" ? 1.0 : 0.0;
            return o;
        }
        std::vector<std::string> candidates = names_;
        for (const char* s : status_names) candidates.emplace_back(s);
        const auto guess = did_you_mean(t.text, candidates);
        fail(t.position, "no column \"" + t.text + "\"" +
                             (guess ? " (did you mean \"" + *guess + "\"?)" : std::string(" (see sweep info for the columns)")));
    }

    static bool text_side(const Operand& o) { return o.kind == Operand::Kind::text || o.text_column; }

    void check_types(Node& node, std::size_t position) {
        for (auto* pair : {&node.a, &node.b}) {  // status == 'not run': the status name as its code
            Operand& other = pair == &node.a ? node.b : node.a;
            if (pair->kind == Operand::Kind::column && pair->name == "status" && other.kind == Operand::Kind::text) {
                const int code = status_code(other.text);
                if (code < 0) fail(other.position, "\"" + other.text + "\" is not a status (ok, failed, flagged, not_run)");
                other.kind = Operand::Kind::number;
                other.number = code;
            }
        }
        if (text_side(node.a) == text_side(node.b)) return;
        const Operand& column = node.a.kind == Operand::Kind::column ? node.a : node.b;
        if (column.kind != Operand::Kind::column) fail(position, "cannot compare a number with a string");
        fail(position, text_side(column) ? "\"" + column.name + "\" holds text: compare it with a 'string'"
                                         : "\"" + column.name + "\" holds numbers: compare it with a number");
    }

    std::vector<Token> tokens_;
    std::size_t next_ = 0;
    const std::vector<std::string>& names_;
    const std::vector<bool>& is_text_;
    std::vector<std::string>& columns_;
    std::vector<bool>& column_is_text_;
};

}  // namespace

bool Node::eval(const Block& block, std::size_t row) const {
    switch (kind) {
    case Kind::or_: return left->eval(block, row) || right->eval(block, row);
    case Kind::and_: return left->eval(block, row) && right->eval(block, row);
    case Kind::not_: return !left->eval(block, row);
    case Kind::truthy: {
        const double v = number_of(a, block, row);
        return v != 0.0 && !std::isnan(v);
    }
    case Kind::compare: break;
    }
    const bool text = a.kind == Operand::Kind::text || (a.kind == Operand::Kind::column && a.text_column);
    if (text) return compare(op, text_of(a, block, row), text_of(b, block, row));
    return compare(op, number_of(a, block, row), number_of(b, block, row));
}

Filter::Filter(const std::string& expression, const std::vector<std::string>& names, const std::vector<bool>& is_text) {
    root_ = Parser(expression, names, is_text, columns_, column_is_text_).parse();
}
Filter::~Filter() = default;
Filter::Filter(Filter&&) noexcept = default;
Filter& Filter::operator=(Filter&&) noexcept = default;

bool Filter::keep(const Block& block, std::size_t row) const { return root_->eval(block, row); }

}  // namespace sweep::rows
