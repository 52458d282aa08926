#include "core/sst/classic_header.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/common/errors.hpp"

namespace otec {
namespace {

// Headers are read from the first 16 MiB; one longer than that is left to the library.
constexpr std::size_t kHeaderPrefix = std::size_t{16} << 20;
struct BeyondPrefix {};

// Cursor over the header bytes; the spec's numbers are big-endian.
class HeaderReader {
 public:
  HeaderReader(std::vector<unsigned char> bytes, std::uint64_t file_size, std::string path, int version)
      : bytes_(std::move(bytes)), file_size_(file_size), path_(std::move(path)), wide_(version == 5) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ": corrupt NetCDF classic header (" + what + ")");
  }
  std::uint64_t number(int size) {
    if (at_ + static_cast<std::size_t>(size) > bytes_.size()) ends_early();
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) v = v << 8U | bytes_[at_++];
    return v;
  }
  std::uint64_t u32() { return number(4); }
  std::uint64_t count() { return number(wide_ ? 8 : 4); }  // NON_NEG: 4 bytes, 8 in CDF-5
  void skip(std::uint64_t n) {
    if (n > bytes_.size() - at_) ends_early();
    at_ += static_cast<std::size_t>(n);
  }
  // `n` items of at least `min_bytes` each must fit in what is left of the file.
  void require_fits(std::uint64_t n, std::uint64_t min_bytes, const char* what) const {
    if (min_bytes > 0 && n > (file_size_ - std::min<std::uint64_t>(at_, file_size_)) / min_bytes) {
      fail(std::string(what) + " count " + std::to_string(n) + " exceeds the file size");
    }
  }
  void name() {
    const std::uint64_t length = count();
    if (length == 0 || length > 256) fail("name length " + std::to_string(length));
    skip((length + 3) / 4 * 4);
  }
  // A list header: tag (0 = absent, else `expected`) and element count.
  std::uint64_t list(std::uint64_t expected, std::uint64_t min_element_bytes, const char* what) {
    const std::uint64_t tag = u32(), n = count();
    if (tag == 0 && n == 0) return 0;
    if (tag != expected) fail(std::string(what) + " list tag");
    require_fits(n, min_element_bytes, what);
    return n;
  }
  void attributes() {
    const std::uint64_t n = list(0x0C, 12, "attribute");
    for (std::uint64_t a = 0; a < n; ++a) {
      name();
      const std::uint64_t type = u32(), values = count();
      const std::uint64_t size = type_size(type);
      require_fits(values, size, "attribute value");
      skip((values * size + 3) / 4 * 4);
    }
  }
  std::uint64_t type_size(std::uint64_t type) const {
    switch (type) {
      case 1:
      case 2:
      case 7:
        return 1;  // byte, char, ubyte
      case 3:
      case 8:
        return 2;  // short, ushort
      case 4:
      case 5:
      case 9:
        return 4;  // int, float, uint
      case 6:
      case 10:
      case 11:
        return 8;  // double, int64, uint64
      default:
        fail("type " + std::to_string(type));
    }
  }
  bool wide() const { return wide_; }
  void ends_early() const {
    if (bytes_.size() < file_size_) throw BeyondPrefix{};
    fail("ends early");
  }

 private:
  std::vector<unsigned char> bytes_;
  std::uint64_t file_size_;
  std::string path_;
  bool wide_;
  std::size_t at_ = 4;  // after the magic
};

}  // namespace

void check_classic_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;  // the library reports it
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::vector<unsigned char> bytes(static_cast<std::size_t>(std::min<std::uint64_t>(size, kHeaderPrefix)));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (bytes.size() < 4 || bytes[0] != 'C' || bytes[1] != 'D' || bytes[2] != 'F') return;
  const int version = bytes[3];
  if (version != 1 && version != 2 && version != 5) return;  // the library says "unknown format"
  HeaderReader h(std::move(bytes), size, path, version);
  try {
    // Each record holds at least one byte, so more records than file bytes cannot be there
    // (all ones is STREAMING: a count still being written).
    const std::uint64_t numrecs = h.count();
    const std::uint64_t streaming = h.wide() ? ~std::uint64_t{0} : 0xFFFFFFFFULL;
    if (numrecs != streaming) h.require_fits(numrecs, 1, "record");
    const std::uint64_t dims = h.list(0x0A, 8, "dimension");
    std::vector<std::uint64_t> lengths;  // 0: the record (unlimited) dimension
    for (std::uint64_t d = 0; d < dims; ++d) {
      h.name();
      lengths.push_back(h.count());
    }
    h.attributes();
    const std::uint64_t vars = h.list(0x0B, 24, "variable");
    for (std::uint64_t v = 0; v < vars; ++v) {
      h.name();
      const std::uint64_t rank = h.count();
      h.require_fits(rank, h.wide() ? 8 : 4, "variable dimension");
      bool record = false;
      for (std::uint64_t r = 0; r < rank; ++r) {
        const std::uint64_t id = h.count();
        if (id >= dims) h.fail("dimension id out of range");
        record = record || (r == 0 && lengths[id] == 0);
      }
      h.attributes();
      h.type_size(h.u32());
      const std::uint64_t vsize = h.count(), begin = h.number(version == 1 ? 4 : 8);
      // A fixed-size variable's data lies at [begin, begin + vsize) (vsize saturates for
      // variables over 4 GiB in CDF-1/2): past the end of the file, the file is truncated.
      const bool saturated = !h.wide() && vsize >= 0xFFFFFFFCULL;
      if (!record && !saturated && (begin > size || vsize > size - begin)) {
        h.fail("a variable's data ends past the end of the file: truncated?");
      }
    }
  } catch (const BeyondPrefix&) {
    // A header longer than the prefix: nothing wrong found so far.
  }
}

}  // namespace otec
