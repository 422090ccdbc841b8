// Measured profiles from CSV and HDF5 files, and the errors for missing, unreadable or mis-spaced files.
#include <gtest/gtest.h>

#include <cstdio>

#include <hdf5.h>
#include <fstream>

#include "models/dymol/generated_profiles.hpp"
#include "models/dymol/input.hpp"
#include "models/dymol/plugin.hpp"
#include "models/dymol/profile_file.hpp"
#include "sweep/error.hpp"
#include "test_support.hpp"

namespace {

using namespace sweep::models::dymol;
namespace fs = std::filesystem;

class DymolProfileFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("dymol_profile_test_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p;
    }
    fs::path dir_;
};

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no exception)";
}

TEST_F(DymolProfileFile, ReadsCsvWithCommentsAndAnyColumnOrder) {
    const auto file = write("p.csv", "# a profile\nleft_in,distance_in,right_in\n0.5,2.027,0.25\n-0.5,4.054,0.75\n0,6.081,1\n");
    const ProfileData d = read_profile_csv(file);
    EXPECT_NEAR(d.spacing_in, 2.027, 1e-12);
    EXPECT_EQ(d.right_in, (std::vector<double>{0.25, 0.75, 1.0}));
    EXPECT_EQ(d.left_in, (std::vector<double>{0.5, -0.5, 0.0}));
}

TEST_F(DymolProfileFile, HdfRoundTrip) {
    ProfileData d{0.5, {0.0, 0.1, 0.2, 0.3}, {0.0, -0.1, -0.2, -0.3}};
    const fs::path file = dir_ / "p.h5";
    write_profile_hdf5(file, d);
    const ProfileData back = read_profile_hdf5(file);
    EXPECT_EQ(back.spacing_in, 0.5);
    EXPECT_EQ(back.right_in, d.right_in);
    EXPECT_EQ(back.left_in, d.left_in);
}

TEST_F(DymolProfileFile, CsvErrorsNameTheFileAndLine) {
    const auto no_header = write("a.csv", "x,y\n1,2\n");
    EXPECT_EQ(message_of([&] { read_profile_csv(no_header); }),
              no_header.string() + ": line 1: expected a header naming the columns distance_in, right_in, left_in");
    const auto bad_number = write("b.csv", "distance_in,right_in,left_in\n1,0,0\n2,abc,0\n");
    EXPECT_EQ(message_of([&] { read_profile_csv(bad_number); }),
              bad_number.string() + ": line 3: column right_in: expected a number, got \"abc\"");
    const auto uneven = write("c.csv", "distance_in,right_in,left_in\n1,0,0\n2,0,0\n3.5,0,0\n");
    EXPECT_EQ(message_of([&] { read_profile_csv(uneven); }),
              uneven.string() + ": non-uniform spacing: distance step 1.5 in between data rows 2 and 3 (the first step is 1 in)");
}

TEST_F(DymolProfileFile, HdfErrorsNameTheFileAndObject) {
    const auto not_hdf = write("x.h5", "this is not HDF5\n");
    EXPECT_EQ(message_of([&] { read_profile_hdf5(not_hdf); }), not_hdf.string() + ": not an HDF5 file");
    ProfileData d{0.5, {0.0, 0.1, 0.2}, {0.0, 0.1}};
    const fs::path uneven = dir_ / "uneven.h5";
    write_profile_hdf5(uneven, d);
    EXPECT_EQ(message_of([&] { read_profile_hdf5(uneven); }),
              uneven.string() + ": datasets /right_in and /left_in differ in length (3 and 2)");
}

nlohmann::json measured_input(const fs::path& file) {
    auto input = dymol_test::truck_input();
    input["profile"] = {{"spacing_in", 0.5}, {"measured", {{"file", file.string()}}}};
    return input;
}

TEST_F(DymolProfileFile, HdfMissingAttributeOrDataset) {
    ProfileData d{0.5, {0.0, 0.1, 0.2}, {0.0, 0.1, 0.2}};
    const fs::path file = dir_ / "p.h5";
    write_profile_hdf5(file, d);
    const ProfileData ok = read_profile_hdf5(file);
    EXPECT_EQ(ok.right_in.size(), 3u);
    // A file without the attribute and with a dataset missing: rewrite it by hand.
    {
        const hid_t h5 = H5Fcreate((dir_ / "bare.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(h5, 0);
        H5Fclose(h5);
    }
    EXPECT_EQ(message_of([&] { read_profile_hdf5(dir_ / "bare.h5"); }),
              (dir_ / "bare.h5").string() + ": /: missing attribute spacing_in (expected a float, in)");
}

TEST_F(DymolProfileFile, CheckRejectsMissingUnreadableAndMisSpacedFiles) {
    const auto model = sweep::models::make_dymol_model();
    const fs::path missing = dir_ / "missing.csv";
    EXPECT_EQ(message_of([&] { model->check(measured_input(missing)); }),
              "/profile/measured/file: " + missing.string() + ": cannot open the profile file");
    const auto garbage = write("garbage.csv", "\x01\x02\x03 binary junk\n");
    EXPECT_EQ(message_of([&] { model->check(measured_input(garbage)); }),
              "/profile/measured/file: " + garbage.string() +
                  ": line 1: expected a header naming the columns distance_in, right_in, left_in");
    const auto coarse = write("coarse.csv", "distance_in,right_in,left_in\n2.027,0,0\n4.054,0,0\n6.081,0,0\n");
    EXPECT_EQ(message_of([&] { model->check(measured_input(coarse)); }),
              "/profile/measured/file: " + coarse.string() + ": profile spacing 2.027 in differs from profile.spacing_in = 0.5 in");
    ProfileData d{1.0, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    const fs::path h5 = dir_ / "coarse.h5";
    write_profile_hdf5(h5, d);
    EXPECT_EQ(message_of([&] { model->check(measured_input(h5)); }),
              "/profile/measured/file: " + h5.string() + ": profile spacing 1 in differs from profile.spacing_in = 0.5 in");
    auto too_long = measured_input(coarse);
    too_long["profile"]["spacing_in"] = 2.027;
    too_long["profile"]["length_in"] = 100.0;
    EXPECT_EQ(message_of([&] { model->check(too_long); }),
              "/profile/length_in: value 100 out of range (expected a number <= 6.081, the length of " + coarse.string() + ")");
}

TEST_F(DymolProfileFile, RelativePathIsTakenFromBaseDir) {
    write("rel.csv", "distance_in,right_in,left_in\n0.5,0,0\n1.0,0,0\n1.5,0,0\n");
    auto input = measured_input("rel.csv");
    input["profile"]["measured"]["base_dir"] = dir_.string();
    EXPECT_NO_THROW(sweep::models::make_dymol_model()->check(input));
}

// The measured-profile path end to end: the reference crossing written to a file (CSV and HDF5) and
// read back as a measured profile gives the same run as the generated crossing, to the last bit
// (the heights are written with 17 significant digits).
TEST_F(DymolProfileFile, MeasuredCrossingReproducesGeneratedCrossing) {
    auto generated = dymol_test::truck_input();
    generated["crossing"] = {{"approach_length_in", 200}, {"departure_length_in", 300}, {"ramp_length_in", 36},
                             {"gap_width_in", 2.5}, {"flangeway_width_in", 2.5}, {"rail_top_width_in", 3},
                             {"middle_length_in", 56}, {"ramp_toe_step_in", 0.25}, {"ramp_rise_in", 2.0},
                             {"gap_depth_in", 1.0}, {"rail_height_in", 0.5}, {"flangeway_depth_in", 1.5}};
    generated["profile"] = {{"spacing_in", 0.5}};
    const Params p = parse_params(generated);
    ProfileData d;
    d.spacing_in = 0.5;
    std::string csv = "distance_in,right_in,left_in\n";
    char row[128];
    for (int g = 1; g <= 1500; ++g) {
        const double h = crossing_height_in(*p.crossing, g * 0.5);
        d.right_in.push_back(h);
        d.left_in.push_back(h);
        std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g\n", g * 0.5, h, h);
        csv += row;
    }
    const auto csv_file = write("crossing.csv", csv);
    const fs::path h5_file = dir_ / "crossing.h5";
    write_profile_hdf5(h5_file, d);
    const auto model = sweep::models::make_dymol_model();
    const auto expected = dymol_test::scalars(model->run(generated, {}));
    for (const auto& file : {csv_file, h5_file}) {
        const auto result = model->run(measured_input(file), {});
        ASSERT_TRUE(result.ok()) << result.message;
        const auto got = dymol_test::scalars(result);
        for (const auto& [name, value] : expected) EXPECT_EQ(got.at(name), value) << file << " " << name;
    }
}

}  // namespace
