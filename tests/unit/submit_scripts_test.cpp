// sweep submit's pieces: starting a program without a shell.
#include <string>

#include <gtest/gtest.h>

#include "subprocess.hpp"

namespace sweep::cli {
namespace {

TEST(Capture, SeparatesStdoutAndStderrAndReportsTheStatus) {
    const auto r = capture({"bash", "-c", "printf out; printf err >&2; exit 3"});
    EXPECT_EQ(r.status, 3);
    EXPECT_EQ(r.out, "out");
    EXPECT_EQ(r.err, "err");
}

TEST(Capture, ArgvArrivesUnparsed) {
    const std::string hostile = "a b'\"$(touch PWNED)`x`;\n*";
    const auto r = capture({"printf", "%s|%s", hostile, "--"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, hostile + "|--");
}

TEST(Capture, RunsInTheGivenFolder) {
    const auto r = capture({"pwd", "-P"}, "/usr/bin");
    EXPECT_EQ(r.out, "/usr/bin\n");
    const auto missing = capture({"pwd"}, "/no/such/folder");
    EXPECT_EQ(missing.status, 127);
    EXPECT_EQ(missing.err, "cannot start pwd in /no/such/folder: No such file or directory");
}

TEST(Capture, LargeOutputOnBothPipesDoesNotBlock) {
    const auto r = capture({"bash", "-c", "head -c 300000 /dev/zero >&2; head -c 500000 /dev/zero; head -c 300000 /dev/zero >&2"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.size(), 500000u);
    EXPECT_EQ(r.err.size(), 600000u);
}

TEST(Capture, AProgramThatCannotStartIs127) {
    const auto r = capture({"sweep-no-such-program"});
    EXPECT_EQ(r.status, 127);
    EXPECT_EQ(r.err, "cannot start sweep-no-such-program: No such file or directory");
    EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace sweep::cli
