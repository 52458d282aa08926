#include "core/experiment/checkpoint_file.hpp"

#include <netcdf.h>
#include <netcdf_mem.h>

#include <cstdlib>

#include "core/common/errors.hpp"

namespace otec {

CheckpointFileWriter::CheckpointFileWriter(std::string path) : path_(std::move(path)) {
  ok(nc_create_mem(path_.c_str(), NC_NETCDF4, std::size_t{1} << 20, &id_), "create");
}

CheckpointFileWriter::~CheckpointFileWriter() {
  if (id_ >= 0) nc_abort(id_);  // only when building the file failed
}

void CheckpointFileWriter::ok(int status, const std::string& what) const {
  if (status != NC_NOERR) throw RunError("writing checkpoint " + path_ + ": " + what + ": " + nc_strerror(status));
}

int CheckpointFileWriter::dim(const std::string& name, std::size_t length) {
  int d = -1;
  if (nc_inq_dimid(id_, name.c_str(), &d) == NC_NOERR) return d;
  ok(nc_def_dim(id_, name.c_str(), length, &d), name);
  return d;
}

int CheckpointFileWriter::var(const std::string& name, nc_type type, const std::vector<int>& dims,
                              const std::string& long_name) {
  int v = -1;
  ok(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &v), name);
  text(v, "long_name", long_name);
  return v;
}

void CheckpointFileWriter::text(int var, const std::string& name, const std::string& value) {
  ok(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), name);
}

void CheckpointFileWriter::integer(const std::string& name, long long value) {
  ok(nc_put_att_longlong(id_, NC_GLOBAL, name.c_str(), NC_INT64, 1, &value), name);
}

void CheckpointFileWriter::integers(const std::string& name, const std::vector<int>& values) {
  ok(nc_put_att_int(id_, NC_GLOBAL, name.c_str(), NC_INT, values.size(), values.data()), name);
}

void CheckpointFileWriter::real(const std::string& name, double value) {
  ok(nc_put_att_double(id_, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value), name);
}

void CheckpointFileWriter::put(int var, const float* data) { ok(nc_put_var_float(id_, var, data), "data"); }
void CheckpointFileWriter::put(int var, const double* data) { ok(nc_put_var_double(id_, var, data), "data"); }
void CheckpointFileWriter::put(int var, const long long* data) { ok(nc_put_var_longlong(id_, var, data), "data"); }
void CheckpointFileWriter::put(int var, const int* data) { ok(nc_put_var_int(id_, var, data), "data"); }
void CheckpointFileWriter::put(int var, const char* data) { ok(nc_put_var_text(id_, var, data), "data"); }

std::string CheckpointFileWriter::close() {
  NC_memio memory{};
  const int status = nc_close_memio(id_, &memory);
  id_ = -1;
  ok(status, "close");
  std::string bytes(static_cast<const char*>(memory.memory), memory.size);
  std::free(memory.memory);
  return bytes;
}

void CheckpointFileReader::fail(const std::string& what) const {
  throw InputError(path_ + ": not a readable otec-crl checkpoint (" + what + ")");
}

long long CheckpointFileReader::integer(const std::string& name) const { return static_cast<long long>(real(name)); }

double CheckpointFileReader::real(const std::string& name) const {
  const auto v = file_.numeric_attribute(NC_GLOBAL, name);
  if (!v || v->empty()) fail("attribute " + name + " missing");
  return (*v)[0];
}

std::vector<int> CheckpointFileReader::integers(const std::string& name) const {
  const auto v = file_.numeric_attribute(NC_GLOBAL, name);
  if (!v) fail("attribute " + name + " missing");
  return {v->begin(), v->end()};
}

std::string CheckpointFileReader::text(const std::string& name) const {
  const auto v = file_.text_attribute(NC_GLOBAL, name);
  if (!v) fail("attribute " + name + " missing");
  return *v;
}

std::string CheckpointFileReader::optional_text(const std::string& name) const {
  return file_.text_attribute(NC_GLOBAL, name).value_or("");
}

std::string CheckpointFileReader::optional_text_variable(const std::string& name) const {
  const auto id = file_.find_variable(name);
  if (!id) return "";
  const auto dims = file_.variable_dimensions(*id);
  if (file_.variable_type(*id) != NC_CHAR || dims.size() != 1) fail("variable " + name + " is no text");
  std::string text(dims.front().length, '\0');
  if (nc_get_var_text(file_.id(), *id, text.data()) != NC_NOERR) fail("variable " + name + " unreadable");
  return text;
}

Eigen::VectorXf CheckpointFileReader::floats(const std::string& name, Eigen::Index expected) const {
  const std::vector<double> values = doubles(name);
  if (static_cast<Eigen::Index>(values.size()) != expected) fail("variable " + name + " has the wrong size");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), expected).cast<float>();
}

std::vector<long long> CheckpointFileReader::int64s(const std::string& name) const {
  const auto id = file_.find_variable(name);
  if (!id) fail("variable " + name + " missing");
  std::size_t length = 1;
  for (const auto& d : file_.variable_dimensions(*id)) length *= d.length;
  std::vector<long long> values(length);
  if (nc_get_var_longlong(file_.id(), *id, values.data()) != NC_NOERR) fail("variable " + name + " unreadable");
  return values;
}

std::vector<double> CheckpointFileReader::doubles(const std::string& name) const {
  const auto id = file_.find_variable(name);
  if (!id) fail("variable " + name + " missing");
  return file_.read_all_doubles(*id);
}

}  // namespace otec
