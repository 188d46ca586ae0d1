#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::expect_input_error;

Packing packing_with_contacts() {
  Packing p = testing::simple_cubic(3, 1e-3, 1e-4);
  p.material.friction = 0.1;
  p.material.youngs_modulus = 5e9;
  p.velocity[2] = Eigen::Vector3d(1, 2, 3);
  p.angular_velocity[1] = Eigen::Vector3d(-4, 5, 6);
  p.has_contacts = true;
  StoredContact c;
  c.i = 0;
  c.j = 1;
  c.image = Eigen::Vector3i(0, 0, 1);
  c.tangential_displacement = Eigen::Vector3d(1e-9, 2e-9, 0);
  c.normal_force = 0.5;
  c.tangential_force = Eigen::Vector3d(0.01, -0.02, 0);
  p.contacts.push_back(c);
  return p;
}

TEST(GranetHdf5, SeriesRoundTripsEveryField) {
  std::vector<PackingState> states(3);
  for (std::size_t k = 0; k < states.size(); ++k) {
    states[k].packing = packing_with_contacts();
    states[k].packing.position[0][0] += 1e-6 * k;
    states[k].label = "sigma1=" + std::to_string(k);
    states[k].step = 1000 * static_cast<std::int64_t>(k);
    states[k].time = 0.5 * k;
    states[k].imposed_stress(0, 0) = 1e4 * (k + 1);
    states[k].strain(0, 0) = 1e-3 * k;
  }
  const std::string path = testing::scratch_path("series.h5");
  write_granet_hdf5(path, states);
  EXPECT_EQ(count_granet_hdf5_states(path), 3u);
  const auto back = read_granet_hdf5(path);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Packing& a = states[k].packing;
    const Packing& b = back[k].packing;
    EXPECT_EQ(back[k].label, states[k].label);
    EXPECT_EQ(back[k].step, states[k].step);
    EXPECT_EQ(back[k].time, states[k].time);
    EXPECT_EQ(back[k].imposed_stress(0, 0), states[k].imposed_stress(0, 0));
    EXPECT_TRUE(std::isnan(back[k].imposed_stress(1, 1)));  // not imposed
    EXPECT_EQ(back[k].strain, states[k].strain);
    EXPECT_EQ(b.cell.h(), a.cell.h());
    EXPECT_EQ(b.material.friction, 0.1);
    EXPECT_EQ(b.material.youngs_modulus, 5e9);
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.position, a.position);
    EXPECT_EQ(b.diameter, a.diameter);
    EXPECT_EQ(b.velocity, a.velocity);
    EXPECT_EQ(b.angular_velocity, a.angular_velocity);
    ASSERT_TRUE(b.has_contacts);
    ASSERT_EQ(b.contacts.size(), 1u);
    EXPECT_EQ(b.contacts[0].image, a.contacts[0].image);
    EXPECT_EQ(b.contacts[0].tangential_displacement, a.contacts[0].tangential_displacement);
    EXPECT_EQ(b.contacts[0].normal_force, a.contacts[0].normal_force);
    EXPECT_EQ(b.contacts[0].tangential_force, a.contacts[0].tangential_force);
  }
  ReadOptions options;
  options.state = 1;
  EXPECT_EQ(read_packing(path, options).packing.position[0], states[1].packing.position[0]);
  EXPECT_EQ(read_packing(path).packing.position[0], states[2].packing.position[0]);  // last by default
  options.state = 5;
  expect_input_error([&] { read_packing(path, options); }, {"state 5", "3 state(s)"});
  // The file material is used unless the command line overrides it.
  options.state = 0;
  options.material.friction = 0.7;
  EXPECT_EQ(read_packing(path, options).packing.material.friction, 0.7);
  EXPECT_EQ(read_packing(path, options).packing.material.youngs_modulus, 5e9);
}

TEST(GranetHdf5, WrappingUpdatesStoredContactImages) {
  Packing p = packing_with_contacts();
  const Eigen::Vector3d before = p.position[1] + p.cell.h() * p.contacts[0].image.cast<double>() - p.position[0];
  p.position[0][2] -= p.cell.h()(2, 2);  // move grain 0 one period down: outside the cell
  const std::string path = testing::scratch_path("unwrapped.h5");
  Packing shifted = p;
  shifted.contacts[0].image[2] -= 1;  // the same contact described from the shifted image
  write_granet_hdf5(path, shifted);
  const ReadResult r = read_packing(path);
  ASSERT_EQ(r.notes.size(), 1u);
  const StoredContact& c = r.packing.contacts[0];
  const Eigen::Vector3d after = r.packing.position[1] + r.packing.cell.h() * c.image.cast<double>() - r.packing.position[0];
  EXPECT_TRUE(after.isApprox(before, 1e-12));
}

/// Writes a good file, then lets `corrupt` damage it through the HDF5 C API.
std::string corrupted(const std::string& name, const std::function<void(hid_t)>& corrupt) {
  const std::string path = testing::scratch_path(name);
  write_granet_hdf5(path, packing_with_contacts());
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  corrupt(file);
  H5Fclose(file);
  return path;
}

void set_int_attribute(hid_t object, const char* name, long long value) {
  H5Adelete(object, name);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name, H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_LLONG, &value);
  H5Aclose(attribute);
  H5Sclose(space);
}

void replace_doubles(hid_t file, const char* path, std::vector<hsize_t> dims, double fill) {
  H5Ldelete(file, path, H5P_DEFAULT);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  std::vector<double> data(total, fill);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dataset = H5Dcreate2(file, path, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(dataset);
  H5Sclose(space);
}

TEST(GranetHdf5, BadFilesNameTheObject) {
  expect_input_error([] { read_granet_hdf5(corrupted("version.h5", [](hid_t f) { set_int_attribute(f, "schema_version", 99); })); },
                     {"version.h5", "schema_version 99", "not supported"});
  expect_input_error([] { read_granet_hdf5(corrupted("noformat.h5", [](hid_t f) { H5Adelete(f, "format"); })); },
                     {"noformat.h5", "not a granet HDF5 file"});
  expect_input_error(
      [] { read_granet_hdf5(corrupted("nodiam.h5", [](hid_t f) { H5Ldelete(f, "/states/000000/grains/diameter", H5P_DEFAULT); })); },
      {"nodiam.h5: /states/000000/grains/diameter", "missing dataset"});
  expect_input_error(
      [] { read_granet_hdf5(corrupted("shape.h5", [](hid_t f) { replace_doubles(f, "/states/000000/grains/position", {27, 2}, 1e-3); })); },
      {"/states/000000/grains/position", "expected shape (27,3), found (27,2)"});
  expect_input_error(
      [] { read_granet_hdf5(corrupted("nan.h5", [](hid_t f) { replace_doubles(f, "/states/000000/grains/velocity", {27, 3}, NAN); })); },
      {"/states/000000/grains/velocity", "non-finite"});
  expect_input_error(
      [] { read_granet_hdf5(corrupted("neg.h5", [](hid_t f) { replace_doubles(f, "/states/000000/grains/diameter", {27}, -1.0); })); },
      {"/states/000000/grains/diameter", "not positive"});
  expect_input_error(
      [] { read_granet_hdf5(corrupted("count.h5", [](hid_t f) { set_int_attribute(f, "n_states", 2); })); },
      {"/states/000001", "missing group"});
  ReadOptions as_hdf5;
  as_hdf5.format = PackingFormat::granet_hdf5;
  expect_input_error([&] { read_packing(testing::text_file("text.h5", "1 1 1\n1 0 0 0 0.1\n"), as_hdf5); },
                     {"text.h5", "not an HDF5 file"});
}

/// Replaces a dataset by one of the given shape whose values were never written: its header
/// declares them, the file holds none.
void declare_unwritten(hid_t file, const char* path, hid_t type, std::vector<hsize_t> dims) {
  H5Ldelete(file, path, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  H5Dclose(H5Dcreate2(file, path, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Sclose(space);
}

// Found while fuzzing the granet HDF5 reader (an input crafted for its fuzz target,
// fuzz/corpus/granet_hdf5/huge_declared_ids.h5): a header declaring 10^12 ids made the reader
// allocate 8 TB before reading any.
TEST(GranetHdf5, ValuesDeclaredButNotInTheFileAreAnErrorNotAnAllocation) {
  expect_input_error(
      [] {
        read_granet_hdf5(corrupted("huge.h5", [](hid_t f) {
          declare_unwritten(f, "/states/000000/grains/id", H5T_STD_I64LE, {1000000000000ULL});
        }));
      },
      {"huge.h5: /states/000000/grains/id", "declares 1000000000000 values of 8 bytes but holds 0 bytes"});
  expect_input_error(
      [] {
        read_granet_hdf5(corrupted("unwritten.h5", [](hid_t f) {
          declare_unwritten(f, "/states/000000/grains/position", H5T_IEEE_F64LE, {27, 3});
        }));
      },
      {"unwritten.h5: /states/000000/grains/position", "declares 81 values"});
}

// Found by fuzzing the granet HDF5 reader (fuzz/corpus/granet_hdf5/huge_n_states.h5): reading
// the series reserved n_states states before finding them, a length_error for a corrupt count.
TEST(GranetHdf5, ACorruptStateCountMeetsTheMissingState) {
  expect_input_error(
      [] { read_granet_hdf5(corrupted("nstates.h5", [](hid_t f) { set_int_attribute(f, "n_states", 1000000000000000000LL); })); },
      {"nstates.h5: /states/000001", "missing group"});
}

TEST(GranetHdf5, TruncatedFileIsAnErrorNotACrash) {
  const std::string path = testing::scratch_path("truncated.h5");
  write_granet_hdf5(path, testing::simple_cubic(6, 1e-3, 1e-4));
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  try {
    read_packing(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.h5"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, FailedWriteLeavesTargetUntouched) {
  const std::string path = testing::text_file("atomic.txt", "original\n");
  EXPECT_THROW(write_atomically(path,
                                [](const std::string& temporary) {
                                  std::ofstream(temporary) << "half";
                                  throw InputError("simulated crash");
                                }),
               InputError);
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "original");
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos) << "left behind: " << entry.path();
  }
}

TEST(GranetHdf5, RunIntegersKeepEverySixtyFourBitValue) {
  // Above 2^53 a double skips integers: 2^63 + 1 would come back as 2^63.
  PackingState state;
  state.packing = packing_with_contacts();
  const std::uint64_t seed = (std::uint64_t{1} << 63) + 1, largest = ~std::uint64_t{0};
  state.run_integers["seed"] = seed;
  state.run_integers["largest"] = largest;
  state.run_numbers["sigma1"] = 1e4;
  const std::string path = testing::scratch_path("run-integers.h5");
  write_granet_hdf5(path, std::vector<PackingState>{state});
  const PackingState back = read_granet_hdf5_state(path, -1);
  EXPECT_EQ(back.run_integers.at("seed"), seed);
  EXPECT_EQ(back.run_integers.at("largest"), largest);
  EXPECT_EQ(back.run_numbers.at("sigma1"), 1e4);
  EXPECT_EQ(back.run_numbers.count("seed"), 0u);
}

TEST(AtomicWrite, AFailedWriteIsAnIoErrorNamingThePath) {
  const std::string path = testing::scratch_path("atomic-io.txt");
  try {
    write_atomically(path, [](const std::string& temporary) {
      std::ofstream(temporary) << "half";
      throw IoError(temporary + ": write failed");
    });
    ADD_FAILURE() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write (", 0), 0u) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace granet
