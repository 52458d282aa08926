#pragma once
// The NetCDF-4 calls a checkpoint is written and read with, so each part of a checkpoint
// (checkpoint.cpp) writes and reads its own variables and attributes in a few lines. Errors
// name the file: a write failure is a RunError, anything unreadable an InputError.
#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

#include "core/sst/netcdf_file.hpp"

namespace otec {

// Builds the file in memory (netCDF-C is not thread-safe: callers serialize), so a full disk
// is an error of the final write, not an HDF5 crash at exit. NetCDF-4 files leave define mode
// by themselves, so a part defines its variables and puts their data together.
class CheckpointFileWriter {
 public:
  explicit CheckpointFileWriter(std::string path);
  ~CheckpointFileWriter();
  CheckpointFileWriter(const CheckpointFileWriter&) = delete;
  CheckpointFileWriter& operator=(const CheckpointFileWriter&) = delete;

  // The dimension `name`, defined with `length` the first time it is asked for.
  int dim(const std::string& name, std::size_t length);
  int var(const std::string& name, nc_type type, const std::vector<int>& dims, const std::string& long_name);
  void text(int var, const std::string& name, const std::string& value);
  void text(const std::string& name, const std::string& value) { text(NC_GLOBAL, name, value); }
  void integer(const std::string& name, long long value);
  void integers(const std::string& name, const std::vector<int>& values);
  void real(const std::string& name, double value);
  void put(int var, const float* data);
  void put(int var, const double* data);
  void put(int var, const long long* data);
  void put(int var, const int* data);
  void put(int var, const char* data);
  // The finished file's bytes.
  std::string close();

 private:
  void ok(int status, const std::string& what) const;
  std::string path_;
  int id_ = -1;
};

class CheckpointFileReader {
 public:
  explicit CheckpointFileReader(const std::filesystem::path& path) : path_(path.string()), file_(path_) {}
  [[noreturn]] void fail(const std::string& what) const;
  long long integer(const std::string& name) const;
  double real(const std::string& name) const;
  std::vector<int> integers(const std::string& name) const;
  std::string text(const std::string& name) const;
  // "" when the attribute is absent (checkpoints written before it existed).
  std::string optional_text(const std::string& name) const;
  bool has_variable(const std::string& name) const { return file_.find_variable(name).has_value(); }
  bool has_attribute(const std::string& name) const { return file_.numeric_attribute(NC_GLOBAL, name).has_value(); }
  bool has_text_attribute(const std::string& name) const { return file_.text_attribute(NC_GLOBAL, name).has_value(); }
  // A character variable's text; "" when absent.
  std::string optional_text_variable(const std::string& name) const;
  Eigen::VectorXf floats(const std::string& name, Eigen::Index expected) const;
  std::vector<double> doubles(const std::string& name) const;
  std::vector<long long> int64s(const std::string& name) const;  // an integer variable's values, exactly

 private:
  std::string path_;
  NcFile file_;
};

}  // namespace otec
