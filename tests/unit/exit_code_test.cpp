// The one place errors become exit codes: what each kind of exception ends the process with and says.
#include <filesystem>
#include <new>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <gtest/gtest.h>

#include "cli.hpp"
#include "sweep/error.hpp"
#include "sweep/provenance.hpp"

namespace {

struct Reported {
    int code;
    std::string text;
};

Reported report(const std::exception& e) {
    std::ostringstream err;
    const int code = sweep::cli::report_failure(e, err);
    return {code, err.str()};
}

TEST(ExitCode, InputErrorsAreBadInputWithTheirMessageVerbatim) {
    const auto input = report(sweep::InputError("/runs", "must be a positive integer"));
    EXPECT_EQ(input.code, 2);
    EXPECT_EQ(input.text, "sweep: /runs: must be a positive integer\n");
    const auto file = report(sweep::FileInputError("s.json", "/model", "unknown model \"x\""));
    EXPECT_EQ(file.code, 2);
    EXPECT_EQ(file.text, "sweep: s.json: /model: unknown model \"x\"\n");
    const auto output = report(sweep::OutputError("out.h5: not a sweep results file"));
    EXPECT_EQ(output.code, 2);
    EXPECT_EQ(output.text, "sweep: out.h5: not a sweep results file\n");
}

TEST(ExitCode, FileSystemFailuresAreTheUsersToFix) {
    const std::filesystem::filesystem_error e("cannot create directories", std::filesystem::path("/ro/x"),
                                              std::make_error_code(std::errc::permission_denied));
    const auto r = report(e);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.text.find("internal error"), std::string::npos) << r.text;
}

TEST(ExitCode, ABrokenInvariantIsAnInternalErrorToReport) {
    const auto r = report(std::logic_error("capture: empty argv"));
    EXPECT_EQ(r.code, 4);
    EXPECT_EQ(r.text, std::string("sweep: internal error: capture: empty argv (sweep ") + sweep::build::version() +
                          "; please report this with the command line and the study file)\n");
    EXPECT_EQ(report(sweep::InternalError("a journal batch out of order")).code, 4);
    EXPECT_EQ(report(std::runtime_error("an exception sweep does not throw on purpose")).code, 4);
}

TEST(ExitCode, OutOfMemoryEndsWithTheInternalCodeAndSaysSo) {
    const auto r = report(std::bad_alloc());
    EXPECT_EQ(r.code, 4);
    EXPECT_EQ(r.text, "sweep: out of memory (fewer threads with -j, or a study split with --shard, need less)\n");
}

TEST(ExitCode, AnInterruptionCarriesItsOwnCode) {
    EXPECT_EQ(report(sweep::Error("interrupted", sweep::exit_interrupted)).code, 3);
}

}  // namespace
