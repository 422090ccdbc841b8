// sweep compare A.h5 B.h5 [--tol REL]: runs matched by input, the largest difference per output.
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "printable.hpp"
#include "sweep/compare.hpp"

namespace sweep::cli {
namespace {

struct CompareArgs {
    std::string a, b;
    double tol = -1.0;  // < 0: no tolerance, exit 0 whatever the differences
};

std::string located(double value, std::int64_t run_a, std::int64_t run_b, const std::string& where) {
    std::ostringstream text;
    text.precision(6);
    text << value;
    if (run_a >= 0) text << " (run " << run_a << " in A, " << run_b << " in B: " << printable(where) << ")";
    return text.str();
}

void compare(const CompareArgs& args, Context& context) {
    const Comparison c = compare_results(args.a, args.b);
    std::cout << "A " << printable(args.a) << ": " << c.rows_a << " runs\nB " << printable(args.b) << ": " << c.rows_b << " runs\n";
    std::cout << "runs       " << c.common << " in both (matched by input), " << c.only_a << " only in A, " << c.only_b << " only in B\n";
    std::cout << "status     differs in " << c.status_differs << " of the " << c.common << " runs in both\n";
    std::cout << "columns    " << c.columns.size() << " outputs in both";
    if (!c.columns_only_a.empty()) std::cout << ", " << c.columns_only_a.size() << " only in A";
    if (!c.columns_only_b.empty()) std::cout << ", " << c.columns_only_b.size() << " only in B";
    std::cout << '\n';
    std::size_t over = 0;
    for (const auto& d : c.columns) {
        std::cout << "  " << printable(d.column) << ": max abs diff " << located(d.max_abs, d.abs_run_a, d.abs_run_b, d.abs_where)
                  << "; max rel diff " << located(d.max_rel, d.rel_run_a, d.rel_run_b, d.rel_where) << '\n';
        if (args.tol >= 0 && d.max_rel > args.tol) ++over;
    }
    for (const auto& name : c.columns_only_a) std::cout << "  only in A: " << printable(name) << '\n';
    for (const auto& name : c.columns_only_b) std::cout << "  only in B: " << printable(name) << '\n';
    if (args.tol < 0) return;
    if (over > 0 || c.status_differs > 0) {
        std::cerr << "sweep: compare: " << over << " of " << c.columns.size() << " columns differ by more than --tol " << args.tol
                  << " (relative), " << c.status_differs << " runs differ in status\n";
        context.exit_code = Exit::some_failed;
    }
}

}  // namespace

void setup_compare(CLI::App& app, Context& context) {
    auto args = std::make_shared<CompareArgs>();
    auto* cmd = app.add_subcommand("compare", "match two results files' runs by input and report the largest differences per output");
    cmd->add_option("a", args->a, "results file A (HDF5)")->required();
    cmd->add_option("b", args->b, "results file B (HDF5)")->required();
    cmd->add_option("--tol", args->tol, "exit 1 when a relative difference exceeds REL (or a run's status differs)")
        ->check(CLI::NonNegativeNumber);
    cmd->callback([args, &context] { compare(*args, context); });
}

}  // namespace sweep::cli
