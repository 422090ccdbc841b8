// The golden answer files: every output of a model's reference runs in an exact text form.
//
// A value is written as the shortest decimal that reads back to the same double (std::to_chars;
// std::from_chars reads it back correctly rounded), so the text holds every bit and a one-ulp
// change changes the text. NaN is written "nan" (its sign and payload are not results).
//
//   # comment lines (the header: what the file is and how to regenerate it)
//   case <name>                       one record per model run
//   outcome <to_string(Outcome)>      or "exception <kind>" when run() threw
//   message "<JSON string>"
//   <scalar output name> <value>      indexed outputs with {i} replaced by the index
//   series <name> <count>             followed by <count> lines of one value each
//   digest <name> <count> <hash>      a series stored as its length and a hash of its bits
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace golden {

struct Scalar {
    std::string name;
    double value = 0.0;
    int line = 0;  // in the file it was read from (0: built in memory)
};

struct Series {
    std::string name;
    bool digest = false;         // only count and hash are known
    std::vector<double> values;  // full series
    std::size_t count = 0;       // number of values (both kinds)
    std::uint64_t hash = 0;      // digest_of(values)
    int line = 0;                // the "series"/"digest" line; value k of a full series is on line + 1 + k
};

struct Record {
    std::string name;
    std::string outcome;
    std::string message;
    std::vector<Scalar> scalars;
    std::vector<Series> series;
    int line = 0;  // the "case" line
    int outcome_line = 0, message_line = 0;
};

struct AnswerFile {
    std::vector<std::string> header;  // without the leading "# "
    std::vector<Record> records;
};

// The exact text of a value, and back. parse_value throws std::invalid_argument on anything that is
// not entirely one number.
std::string format_value(double value);
double parse_value(std::string_view text);
// C99 hex float (%a): for reports, where the bits matter.
std::string hex_value(double value);

// FNV-1a (64 bit) over the little-endian bytes of each value's bit pattern, every NaN as one
// canonical quiet NaN.
std::uint64_t digest_of(const std::vector<double>& values);
// A series kept whole, or only as its digest.
Series full_series(std::string name, std::vector<double> values);
Series digest_series(std::string name, const std::vector<double>& values);

std::string write(const AnswerFile& file);
// Throws std::runtime_error "<label>:<line>: <what is wrong>" on malformed text.
AnswerFile parse(std::string_view text, const std::string& label);

}  // namespace golden
