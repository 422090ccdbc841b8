// FORTRAN card images, as the legacy decks and vehicle files are read: a deck of records numbered
// from 1 (the line an editor shows), fields by column, and the Fw.d / Iw input conversions.
//
// Fw.d input: an all-blank field is zero; digits without a decimal point carry d implied decimals
// ("   315" read as F10.2 is 3.15; "15E1" as F7.2 is 1.5); an exponent is E, D or a bare sign
// ("1.5E+02", "1.5D2", "1.5+02"). The value is the correctly rounded reading of the text. Blanks
// inside a field are ignored (BLANK='NULL', the FORTRAN 77 default) unless the caller asks to
// reject them: FORTRAN IV read them as zero digits, so a reader of a FORTRAN IV deck refuses them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sweep::models::fortran {

// The records of `text`, split at "\n", the "\r" of a CRLF file removed (no empty record after a
// final newline).
std::vector<std::string> records(std::string_view text);

// The records of one file. fail() and fail_at() throw FileInputError(file, "line N", message).
class CardDeck {
public:
    CardDeck(std::string_view text, std::string file);

    bool exhausted() const noexcept { return next_ >= cards_.size(); }
    // Only blank records are left.
    bool only_blanks_left() const noexcept;
    // The next record (precondition: !exhausted()); line() is then its line number.
    const std::string& next() { return cards_[next_++]; }
    // Line of the record last read (0 before the first).
    std::size_t line() const noexcept { return next_; }
    const std::string& file() const noexcept { return file_; }

    [[noreturn]] void fail(const std::string& message) const { fail_at(next_, message); }
    [[noreturn]] void fail_at(std::size_t line, const std::string& message) const;

private:
    std::string file_;
    std::vector<std::string> cards_;  // "\r" of a CRLF file removed
    std::size_t next_ = 0;
};

// Columns [first_column, first_column + width) of `card` (1-based, FORTRAN style); columns past the
// end of a short record are missing (a shorter or empty view: they read as blanks).
std::string_view field(std::string_view card, int first_column, int width);

// `text` without blanks at either end.
std::string_view trimmed(std::string_view text);

enum class Blanks { ignored, rejected };

// Fw.d input; nullopt when the field is not a number (or, with Blanks::rejected, has a blank
// between its characters).
std::optional<double> read_real(std::string_view field, int implied_decimals, Blanks blanks = Blanks::ignored);

// Iw input; nullopt when the field is not an integer of at most 18 digits.
std::optional<long long> read_integer(std::string_view field, Blanks blanks = Blanks::ignored);

}  // namespace sweep::models::fortran
