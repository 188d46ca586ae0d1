#pragma once
// Thin RAII and typed helpers over the HDF5 C API, private to the granet HDF5 format.
// Every failure becomes an InputError naming the file and the object path.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "granet/core/error.hpp"

namespace granet::detail {

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class Hid {
public:
  Hid() = default;
  explicit Hid(hid_t id) : id_(id) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid(Hid&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  Hid& operator=(Hid&& other) noexcept;
  ~Hid() { close(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void close();

private:
  hid_t id_ = -1;
};

/// A new HDF5 file held in memory (the core driver, no backing store). Written this way, a full
/// disk fails in write_file_image, where granet sees it, and never inside HDF5, which cannot
/// close a file whose writes failed and crashes when it tries again at exit.
Hid create_file_in_memory(const std::string& name);
/// The image of `file` (flushed) written to `path`; IoError naming `path` if that fails.
void write_file_image(hid_t file, const std::string& path);

/// An open group (or file root) with the file name kept for messages.
struct H5Location {
  hid_t id;
  std::string file;
  std::string path;  ///< HDF5 path of this group, "/" for the root
  std::string where(const std::string& name) const {
    return file + ": " + (path == "/" ? "/" + name : path + "/" + name);
  }
};

/// Turns off HDF5's own error printing for the lifetime of the object.
class QuietHdf5Errors {
public:
  QuietHdf5Errors();
  ~QuietHdf5Errors();

private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

bool has_link(const H5Location& at, const std::string& name);
Hid open_group(const H5Location& at, const std::string& name);
Hid create_group(const H5Location& at, const std::string& name);

void write_doubles(const H5Location& at, const std::string& name, const double* data, std::vector<hsize_t> dims);
void write_int64s(const H5Location& at, const std::string& name, const long long* data, std::vector<hsize_t> dims);
void write_int32s(const H5Location& at, const std::string& name, const int* data, std::vector<hsize_t> dims);

/// Reads a dataset whose shape must be `dims` (a 0 entry accepts any extent and is filled in).
std::vector<double> read_doubles(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims);
std::vector<long long> read_int64s(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims);
std::vector<int> read_int32s(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims);

/// Rows [first, first + count) of a dataset's first dimension.
struct RowRange {
  hsize_t first = 0, count = 0;
};
/// As read_doubles (and the integer readers), `dims` checked and filled in the same way, but
/// only the rows `rows` are read: an HDF5 hyperslab, so that a large dataset can be read in
/// blocks. The rows must lie inside the dataset.
std::vector<double> read_double_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                     RowRange rows);
std::vector<long long> read_int64_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                       RowRange rows);
std::vector<int> read_int32_rows(const H5Location& at, const std::string& name, std::vector<hsize_t>& dims,
                                 RowRange rows);

void write_attribute(hid_t object, const std::string& name, const std::string& value);
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, long long value);
/// Stored as H5T_STD_U64LE: every 64-bit value exactly (a double keeps 53 bits).
void write_attribute(hid_t object, const std::string& name, std::uint64_t value);
bool has_attribute(hid_t object, const std::string& name);
/// Names of an object's attributes, in creation-independent (name) order.
std::vector<std::string> attribute_names(hid_t object);
/// Whether the attribute holds a string (else a number).
bool is_string_attribute(hid_t object, const std::string& name);
/// Whether the attribute holds an unsigned integer.
bool is_unsigned_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name, const std::string& where);
double read_double_attribute(hid_t object, const std::string& name, const std::string& where);
long long read_int_attribute(hid_t object, const std::string& name, const std::string& where);
std::uint64_t read_unsigned_attribute(hid_t object, const std::string& name, const std::string& where);

}  // namespace granet::detail
