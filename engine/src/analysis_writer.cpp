// /analysis/<method>/<output> in a results file: the indices as 1-D datasets over the inputs
// (S2 as a D x D matrix, NaN on and below the diagonal), with the method, the estimators and the
// sample size as attributes. Written into a copy of the file renamed over it, under the output
// lock: a crash leaves the file as it was, and no `sweep run` or `merge` writes it meanwhile.
#include <cmath>

#include "h5.hpp"
#include "layout.hpp"
#include "sweep/analysis.hpp"
#include "sweep/output_lock.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

void vector_dataset(hid_t group, const std::string& name, const std::vector<double>& v, const std::string& file) {
    h5::Handle d = h5::create_column(group, name, h5::Type::f64, v.size(), std::max<std::size_t>(v.size(), 1), file, false);
    h5::write_rows(d.id(), h5::Type::f64, 0, v.size(), v.data(), file + ": /analysis/.../" + name);
}

void matrix_dataset(hid_t group, const std::string& name, const std::vector<double>& v, std::size_t n, const std::string& file) {
    hsize_t dims[2] = {n, n};
    h5::Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose, file + ": matrix space");
    h5::Handle d(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                 file + ": creating " + name);
    h5::check(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), file + ": writing " + name);
}

// name, name_low, name_high
void interval_datasets(hid_t group, const std::string& name, const std::vector<Interval>& v, const std::string& file) {
    std::vector<double> est, low, high;
    for (const auto& i : v) est.push_back(i.estimate), low.push_back(i.low), high.push_back(i.high);
    vector_dataset(group, name, est, file);
    vector_dataset(group, name + "_low", low, file);
    vector_dataset(group, name + "_high", high, file);
}

void second_order_datasets(hid_t group, const SobolIndices& s, std::size_t d, const std::string& file) {
    std::vector<double> est(d * d, NAN), low(d * d, NAN), high(d * d, NAN);
    for (std::size_t i = 0; i < d; ++i) {
        for (std::size_t j = i + 1; j < d; ++j) {
            est[i * d + j] = s.second[i][j].estimate, low[i * d + j] = s.second[i][j].low, high[i * d + j] = s.second[i][j].high;
        }
    }
    matrix_dataset(group, "S2", est, d, file);
    matrix_dataset(group, "S2_low", low, d, file);
    matrix_dataset(group, "S2_high", high, d, file);
}

hid_t open_or_create(hid_t parent, const std::string& name, const std::string& file, h5::Handle& keep) {
    keep = h5::exists(parent, name) ? h5::open_group(parent, name, file) : h5::create_group(parent, name, file);
    return keep.id();
}

void write_output(hid_t method_group, const AnalysisReport& report, const OutputAnalysis& out, const std::string& file) {
    if (h5::exists(method_group, out.output))
        h5::check(H5Ldelete(method_group, out.output.c_str(), H5P_DEFAULT), file + ": replacing " + out.output);
    h5::Handle group = h5::create_group(method_group, out.output, file);
    h5::Handle names = h5::create_column(group.id(), "input", h5::Type::str, report.inputs.size(), report.inputs.size(), file, false);
    h5::write_string_rows(names.id(), 0, report.inputs, file + ": /analysis/" + report.method + "/" + out.output + "/input");
    h5::write_attr(group.id(), "method", report.method);
    h5::write_attr(group.id(), "estimator", report.estimator);
    h5::write_attr(group.id(), "design_axis", report.design_pointer);
    h5::write_attr(group.id(), "sample_size", static_cast<std::int64_t>(out.blocks_used));
    h5::write_attr(group.id(), "runs_used", static_cast<std::int64_t>(out.blocks_used * report.runs_per_block));
    h5::write_attr(group.id(), "blocks_in_design", static_cast<std::int64_t>(report.blocks));
    h5::write_attr(group.id(), "blocks_dropped", static_cast<std::int64_t>(out.dropped.total()));
    h5::write_attr(group.id(), "blocks_dropped_failed", static_cast<std::int64_t>(out.dropped.failed));
    h5::write_attr(group.id(), "blocks_dropped_flagged", static_cast<std::int64_t>(out.dropped.flagged));
    h5::write_attr(group.id(), "blocks_dropped_not_run", static_cast<std::int64_t>(out.dropped.not_run));
    h5::write_attr(group.id(), "blocks_dropped_non_finite", static_cast<std::int64_t>(out.dropped.non_finite));
    h5::write_attr(group.id(), "bootstrap", "Poisson bootstrap over blocks, percentile intervals");
    h5::write_attr(group.id(), "bootstrap_replicates", static_cast<std::int64_t>(report.bootstrap.replicates));
    h5::write_attr(group.id(), "bootstrap_seed", static_cast<std::int64_t>(report.bootstrap.seed));
    h5::write_attr(group.id(), "confidence", report.bootstrap.confidence);
    if (report.method == "sobol") {
        h5::write_attr(group.id(), "output_mean", out.sobol.mean);
        h5::write_attr(group.id(), "output_variance", out.sobol.variance);
        interval_datasets(group.id(), "S1", out.sobol.first, file);
        interval_datasets(group.id(), "ST", out.sobol.total, file);
        if (report.second_order) second_order_datasets(group.id(), out.sobol, report.inputs.size(), file);
        return;
    }
    h5::write_attr(group.id(), "levels", static_cast<std::int64_t>(report.levels));
    h5::write_attr(group.id(), "delta", report.delta);
    interval_datasets(group.id(), "mu", out.morris.mu, file);
    interval_datasets(group.id(), "mu_star", out.morris.mu_star, file);
    vector_dataset(group.id(), "sigma", out.morris.sigma, file);
}

}  // namespace

void write_analysis(const fs::path& results, const AnalysisReport& report) {
    layout::AtomicFile target(results);
    fs::copy_file(results, target.temp(), fs::copy_options::overwrite_existing);
    {
        auto file = h5::File::open_write(target.temp().string());
        const std::string name = results.string();
        h5::Handle analysis, method;
        const hid_t top = open_or_create(file.id(), "analysis", name, analysis);
        const hid_t group = open_or_create(top, report.method, name, method);
        for (const auto& out : report.outputs) write_output(group, report, out, name);
        method.close();
        analysis.close();
        file.close();
    }
    target.commit();
    h5::trust_written_file(results.string());
}

}  // namespace sweep

namespace sweep {

AnalysisReport run_analysis(const AnalysisRequest& request, bool write_back) {
    if (!write_back) return analyze_results(request);  // a reader: no lock (the folder may be read-only)
    const OutputLock lock(request.results);            // no writer may replace the file between the read and the write
    AnalysisReport report = analyze_results(request);
    write_analysis(request.results, report);
    return report;
}

}  // namespace sweep
