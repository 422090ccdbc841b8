// `sweep export --where`: a small expression over a row's columns, parsed once and evaluated per
// row. Comparisons (== != < <= > >=) of columns, numbers, 'strings' and status names (ok, failed,
// flagged, not_run), joined by and/or/not and parentheses. Nothing else: no calls, no arithmetic.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sweep::rows {

// The referenced columns' values for a block of rows: numbers[k] or texts[k] for column k of
// Filter::columns() (whichever the column's kind is).
struct Block {
    std::vector<std::vector<double>> numbers;
    std::vector<std::vector<std::string>> texts;
};

struct Node;

class Filter {
public:
    // `names` and `is_text` describe the file's columns. Throws InputError("--where", "position N:
    // ...") pointing at the offending character (1-based).
    Filter(const std::string& expression, const std::vector<std::string>& names, const std::vector<bool>& is_text);
    ~Filter();
    Filter(Filter&&) noexcept;
    Filter& operator=(Filter&&) noexcept;

    const std::vector<std::string>& columns() const noexcept { return columns_; }  // referenced, in first-use order
    const std::vector<bool>& column_is_text() const noexcept { return column_is_text_; }
    bool keep(const Block& block, std::size_t row) const;

private:
    std::unique_ptr<Node> root_;
    std::vector<std::string> columns_;
    std::vector<bool> column_is_text_;
};

}  // namespace sweep::rows
