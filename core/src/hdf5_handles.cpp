#include "hdf5_handles.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>

namespace granet::detail {

Hid& Hid::operator=(Hid&& other) noexcept {
  if (this != &other) {
    close();
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}

void Hid::close() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = -1;
}

QuietHdf5Errors::QuietHdf5Errors() {
  H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietHdf5Errors::~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

Hid create_file_in_memory(const std::string& name) {
  Hid access(H5Pcreate(H5P_FILE_ACCESS));
  GRANET_CHECK_IO(access.valid() && H5Pset_fapl_core(access.get(), std::size_t{1} << 20, 0) >= 0,
                  name + ": cannot set up an HDF5 file in memory");
  Hid file(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
  GRANET_CHECK_IO(file.valid(), name + ": cannot create HDF5 file");
  return file;
}

void write_file_image(hid_t file, const std::string& path) {
  GRANET_CHECK_IO(H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0, path + ": flush failed");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  GRANET_CHECK_IO(size > 0, path + ": cannot take the HDF5 file image");
  std::vector<char> image(static_cast<std::size_t>(size));
  GRANET_CHECK_IO(H5Fget_file_image(file, image.data(), image.size()) == size, path + ": cannot take the HDF5 file image");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  GRANET_CHECK_IO(out.good(), path + ": cannot open for writing: " + std::strerror(errno));
  out.write(image.data(), size);
  out.close();
  GRANET_CHECK_IO(!out.fail(), path + ": write failed: " + std::strerror(errno));
}

bool has_link(const H5Location& at, const std::string& name) {
  return H5Lexists(at.id, name.c_str(), H5P_DEFAULT) > 0;
}

Hid open_group(const H5Location& at, const std::string& name) {
  GRANET_REQUIRE(has_link(at, name), at.where(name) + ": missing group");
  Hid group(H5Gopen2(at.id, name.c_str(), H5P_DEFAULT));
  GRANET_REQUIRE(group.valid(), at.where(name) + ": is not a group");
  return group;
}

Hid create_group(const H5Location& at, const std::string& name) {
  Hid group(H5Gcreate2(at.id, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  GRANET_CHECK_IO(group.valid(), at.where(name) + ": cannot create group");
  return group;
}

namespace {

void write_dataset(const H5Location& at, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, const std::vector<hsize_t>& dims) {
  Hid space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Hid dataset(H5Dcreate2(at.id, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  GRANET_CHECK_IO(dataset.valid(), at.where(name) + ": cannot create dataset");
  GRANET_CHECK_IO(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0,
                 at.where(name) + ": write failed");
}

/// The whole dataset, or with `rows` only rows [rows->first, rows->first + rows->count) of its
/// first dimension, read as a hyperslab (the checks of shape and size are of the whole dataset).
template <class T>
std::vector<T> read_dataset(const H5Location& at, const std::string& name, hid_t memory_type, H5T_class_t type_class,
                            std::vector<hsize_t>& dims, const RowRange* rows = nullptr) {
  const std::string where = at.where(name);
  GRANET_REQUIRE(has_link(at, name), where + ": missing dataset");
  Hid dataset(H5Dopen2(at.id, name.c_str(), H5P_DEFAULT));
  GRANET_REQUIRE(dataset.valid(), where + ": is not a dataset");
  Hid type(H5Dget_type(dataset.get()));
  GRANET_REQUIRE(H5Tget_class(type.get()) == type_class,
                 where + (type_class == H5T_FLOAT ? ": expected floating-point data" : ": expected integer data"));
  Hid space(H5Dget_space(dataset.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> actual(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), actual.data(), nullptr);
  auto shape = [](const std::vector<hsize_t>& d) {
    std::string s = "(";
    for (std::size_t k = 0; k < d.size(); ++k) s += (k ? "," : "") + (d[k] ? std::to_string(d[k]) : std::string("N"));
    return s + ")";
  };
  bool matches = actual.size() == dims.size();
  for (std::size_t k = 0; matches && k < dims.size(); ++k) matches = dims[k] == 0 || dims[k] == actual[k];
  GRANET_REQUIRE(matches, where + ": expected shape " + shape(dims) + ", found " + shape(actual));
  dims = actual;
  // A corrupt header (or a dataset never written) may declare far more values than the file
  // holds: checked before allocating, and the count itself without overflow. Compressed data
  // is smaller than its values; HDF5 checks it as it decompresses.
  const hsize_t element = H5Tget_size(type.get());
  GRANET_REQUIRE(element > 0, where + ": unreadable data type (corrupt file?)");
  hsize_t total = 1;
  for (hsize_t d : actual) {
    GRANET_REQUIRE(d == 0 || total <= std::numeric_limits<hsize_t>::max() / element / d,
                   where + ": declares more values than can be addressed (corrupt file?)");
    total *= d;
  }
  Hid creation(H5Dget_create_plist(dataset.get()));
  if (total > 0 && H5Pget_nfilters(creation.get()) == 0) {
    const hsize_t stored = H5Dget_storage_size(dataset.get());
    GRANET_REQUIRE(total * element <= stored, where + ": declares " + std::to_string(total) + " values of " +
                                                  std::to_string(element) + " bytes but holds " + std::to_string(stored) +
                                                  " bytes (truncated or corrupt file?)");
  }
  if (!rows) {
    std::vector<T> values(total);
    if (total > 0) {
      GRANET_REQUIRE(H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0,
                     where + ": read failed (corrupt or truncated file?)");
    }
    return values;
  }
  GRANET_ASSERT(!actual.empty() && rows->first <= actual[0] && rows->count <= actual[0] - rows->first,
                "read_dataset: rows outside the dataset");
  std::vector<hsize_t> start(actual.size(), 0), count = actual;
  start[0] = rows->first;
  count[0] = rows->count;
  hsize_t selected = 1;
  for (hsize_t d : count) selected *= d;
  std::vector<T> values(selected);
  if (selected > 0) {
    GRANET_REQUIRE(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) >= 0,
                   where + ": cannot select rows");
    Hid memory(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
    GRANET_REQUIRE(H5Dread(dataset.get(), memory_type, memory.get(), space.get(), H5P_DEFAULT, values.data()) >= 0,
                   where + ": read failed (corrupt or truncated file?)");
  }
  return values;
}

template <class T>
void write_scalar_attribute(hid_t object, const std::string& name, hid_t type, const T& value) {
  Hid space(H5Screate(H5S_SCALAR));
  Hid attribute(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  GRANET_CHECK_IO(attribute.valid() && H5Awrite(attribute.get(), type, &value) >= 0,
                 "cannot write HDF5 attribute '" + name + "'");
}

Hid open_attribute(hid_t object, const std::string& name, const std::string& where) {
  GRANET_REQUIRE(has_attribute(object, name), where + ": missing attribute '" + name + "'");
  return Hid(H5Aopen(object, name.c_str(), H5P_DEFAULT));
}

}  // namespace

void write_doubles(const H5Location& at, const std::string& name, const double* data, std::vector<hsize_t> dims) {
  write_dataset(at, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, dims);
}
void write_int64s(const H5Location& at, const std::string& name, const long long* data, std::vector<hsize_t> dims) {
  write_dataset(at, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, data, dims);
}
void write_int32s(const H5Location& at, const std::string& name, const int* data, std::vector<hsize_t> dims) {
  write_dataset(at, name, H5T_STD_I32LE, H5T_NATIVE_INT, data, dims);
}
std::vector<double> read_doubles(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims) {
  return read_dataset<double>(at, name, H5T_NATIVE_DOUBLE, H5T_FLOAT, dims);
}
std::vector<long long> read_int64s(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims) {
  return read_dataset<long long>(at, name, H5T_NATIVE_LLONG, H5T_INTEGER, dims);
}
std::vector<int> read_int32s(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims) {
  return read_dataset<int>(at, name, H5T_NATIVE_INT, H5T_INTEGER, dims);
}
std::vector<double> read_double_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                     RowRange rows) {
  return read_dataset<double>(at, name, H5T_NATIVE_DOUBLE, H5T_FLOAT, dims, &rows);
}
std::vector<long long> read_int64_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                       RowRange rows) {
  return read_dataset<long long>(at, name, H5T_NATIVE_LLONG, H5T_INTEGER, dims, &rows);
}
std::vector<int> read_int32_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                 RowRange rows) {
  return read_dataset<int>(at, name, H5T_NATIVE_INT, H5T_INTEGER, dims, &rows);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
  Hid type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Hid space(H5Screate(H5S_SCALAR));
  Hid attribute(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  GRANET_CHECK_IO(attribute.valid() && H5Awrite(attribute.get(), type.get(), value.c_str()) >= 0,
                 "cannot write HDF5 attribute '" + name + "'");
}
void write_attribute(hid_t object, const std::string& name, double value) {
  write_scalar_attribute(object, name, H5T_NATIVE_DOUBLE, value);
}
void write_attribute(hid_t object, const std::string& name, long long value) {
  write_scalar_attribute(object, name, H5T_NATIVE_LLONG, value);
}
void write_attribute(hid_t object, const std::string& name, std::uint64_t value) {
  write_scalar_attribute(object, name, H5T_NATIVE_UINT64, value);
}

bool has_attribute(hid_t object, const std::string& name) { return H5Aexists(object, name.c_str()) > 0; }

std::vector<std::string> attribute_names(hid_t object) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hsize_t position = 0;
  H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &position, collect, &names);
  return names;
}

bool is_string_attribute(hid_t object, const std::string& name) {
  Hid attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT));
  Hid type(H5Aget_type(attribute.get()));
  return H5Tget_class(type.get()) == H5T_STRING;
}

bool is_unsigned_attribute(hid_t object, const std::string& name) {
  Hid attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT));
  Hid type(H5Aget_type(attribute.get()));
  return H5Tget_class(type.get()) == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_NONE;
}

std::string read_string_attribute(hid_t object, const std::string& name, const std::string& where) {
  Hid attribute = open_attribute(object, name, where);
  Hid type(H5Aget_type(attribute.get()));
  GRANET_REQUIRE(H5Tget_class(type.get()) == H5T_STRING, where + ": attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    Hid memory(H5Tcopy(H5T_C_S1));
    H5Tset_size(memory.get(), H5T_VARIABLE);
    GRANET_REQUIRE(H5Aread(attribute.get(), memory.get(), &text) >= 0, where + ": cannot read attribute '" + name + "'");
    std::string value = text ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string buffer(size, '\0');
  GRANET_REQUIRE(H5Aread(attribute.get(), type.get(), buffer.data()) >= 0, where + ": cannot read attribute '" + name + "'");
  return std::string(buffer.c_str());
}

double read_double_attribute(hid_t object, const std::string& name, const std::string& where) {
  Hid attribute = open_attribute(object, name, where);
  double value = 0.0;
  GRANET_REQUIRE(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) >= 0,
                 where + ": attribute '" + name + "' is not a number");
  return value;
}

long long read_int_attribute(hid_t object, const std::string& name, const std::string& where) {
  Hid attribute = open_attribute(object, name, where);
  Hid type(H5Aget_type(attribute.get()));
  GRANET_REQUIRE(H5Tget_class(type.get()) == H5T_INTEGER, where + ": attribute '" + name + "' is not an integer");
  long long value = 0;
  GRANET_REQUIRE(H5Aread(attribute.get(), H5T_NATIVE_LLONG, &value) >= 0, where + ": cannot read attribute '" + name + "'");
  return value;
}

std::uint64_t read_unsigned_attribute(hid_t object, const std::string& name, const std::string& where) {
  Hid attribute = open_attribute(object, name, where);
  std::uint64_t value = 0;
  GRANET_REQUIRE(H5Aread(attribute.get(), H5T_NATIVE_UINT64, &value) >= 0, where + ": cannot read attribute '" + name + "'");
  return value;
}

}  // namespace granet::detail
