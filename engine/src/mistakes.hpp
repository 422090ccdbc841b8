// The mistakes found in one pass over a study, so that all of them (up to a limit) are reported at
// once: the first as a FileInputError carrying the others (FileInputError::also()).
#pragma once

#include <string>
#include <vector>

#include "sweep/error.hpp"
#include "sweep/study.hpp"

namespace sweep {

// The mistakes of one pass over a study, so that all of them (up to `limit`) are reported at once.
class Mistakes {
public:
    static constexpr std::size_t limit = 20;
    void add(const InputError& e) {
        for (const auto& known : errors_)  // one mistake a place (sampled values share theirs)
            if (known.pointer() == e.pointer()) return;
        if (errors_.size() < limit) errors_.push_back(e);
        else ++dropped_;
    }
    // Runs `check`, keeping its InputError instead of letting it end the pass; false if it threw.
    template <class Check>
    bool collect(Check&& check) {
        try {
            check();
            return true;
        } catch (const InputError& e) {
            add(e);
            return false;
        }
    }
    // The first mistake, carrying the others, in the file each sits in.
    [[noreturn]] void raise(const Study& study) const {
        std::vector<std::string> others;
        for (std::size_t i = 1; i < errors_.size(); ++i) {
            auto [where, pointer] = study.locate(errors_[i].pointer());
            others.push_back(FileInputError(where.string(), pointer, errors_[i].message()).what());
        }
        if (dropped_) others.push_back(std::to_string(dropped_) + " more mistakes not shown (the first " + std::to_string(limit) + " are)");
        auto [where, pointer] = study.locate(errors_.front().pointer());
        throw FileInputError(where.string(), pointer, errors_.front().message()).with_also(std::move(others));
    }
    bool empty() const { return errors_.empty(); }

private:
    std::vector<InputError> errors_;
    std::size_t dropped_ = 0;
};

}  // namespace sweep
